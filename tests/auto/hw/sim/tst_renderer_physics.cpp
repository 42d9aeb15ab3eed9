// The ray caster against physics: Lambert's law with ambient, exact normals, cast shadows
// where the geometry puts them, saturation, and the layered (live) path against a full
// render. Expected values are computed here from the scene's definition, not from the
// renderer's buffers.

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "mat_compare.h"
#include "vigil/hw/sim/renderer.h"
#include "vigil/hw/sim/scene.h"

namespace vigil::sim {
namespace {

// World = Vigil camera frame (x right, y up, z towards the camera), camera at the origin.
PinholeCamera frontCamera(int w = 320, int h = 240, double f = 300.0) {
  return PinholeCamera(Intrinsics::centred(w, h, f),
                       Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal().toDenseMatrix(),
                       Eigen::Vector3d::Zero());
}

Eigen::Matrix3d tilt(double degAboutY) {
  return Eigen::AngleAxisd(degAboutY * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

// A uniform plane 2 m away whose normal is turned by tiltDeg about y.
void addPlane(Scene& scene, double tiltDeg, double albedo) {
  auto plane = makeBox({0.0, 0.0, -2.0}, tilt(tiltDeg), {3.0, 3.0, 0.001});
  plane->material = Material::plain(albedo, albedo, albedo);
  plane->objectId = 1;
  scene.add(std::move(plane));
}

TEST(RendererPhysics, PlanePixelIsAlbedoTimesLambertPlusAmbient) {
  for (double tiltDeg : {0.0, 25.0, -40.0}) {
    Scene scene;
    const double albedo = 0.6;
    addPlane(scene, tiltDeg, albedo);
    scene.build();
    const PinholeCamera camera = frontCamera();
    LightRig rig;
    rig.ambient = 0.2;
    const Eigen::Vector3d l(0.4, 0.1, 0.9);
    rig.lights = {LightSource::distant(l, 0.7)};
    const GeometryBuffers buffers = renderGeometry(scene, camera, rig);
    const cv::Mat noiseless = composeFrame(buffers, rig, {true}, SensorModel{0.0}, 1);
    const Eigen::Vector3d n = tilt(tiltDeg) * Eigen::Vector3d::UnitZ();
    const double expected = 255.0 * albedo * (0.2 + 0.7 * std::max(0.0, l.normalized().dot(n)));
    for (int y = 40; y < 200; y += 37) {
      for (int x = 40; x < 280; x += 41) {
        const cv::Vec3b px = noiseless.at<cv::Vec3b>(y, x);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(px[c], expected, 0.5 + 1e-9) << tiltDeg;
        const cv::Vec3f nv = buffers.normals.at<cv::Vec3f>(y, x);
        EXPECT_NEAR(nv[0], n.x(), 1e-6);
        EXPECT_NEAR(nv[1], n.y(), 1e-6);
        EXPECT_NEAR(nv[2], n.z(), 1e-6);
      }
    }
    // With sensor noise, the mean over a patch stays on the law, the spread is sigma.
    const cv::Mat noisy = composeFrame(buffers, rig, {true}, SensorModel{2.0}, 7);
    cv::Mat patch;
    noisy(cv::Rect(60, 60, 200, 120)).convertTo(patch, CV_64F);
    cv::Scalar mean, stddev;
    cv::meanStdDev(patch.reshape(1), mean, stddev);
    EXPECT_NEAR(mean[0], expected, 0.1);
    EXPECT_NEAR(stddev[0], std::sqrt(4.0 + 1.0 / 12.0), 0.1);  // noise + quantisation
  }
}

TEST(RendererPhysics, AmbientOnlyWhenLightFacesAway) {
  Scene scene;
  addPlane(scene, 0.0, 0.5);
  scene.build();
  LightRig rig;
  rig.ambient = 0.3;
  rig.lights = {LightSource::distant({0.0, 0.0, -1.0}, 0.8)};  // behind the plane
  const GeometryBuffers buffers = renderGeometry(scene, frontCamera(), rig);
  const cv::Mat frame = composeFrame(buffers, rig, {true}, SensorModel{0.0}, 1);
  EXPECT_EQ(frame.at<cv::Vec3b>(120, 160)[1], static_cast<int>(std::lround(255 * 0.5 * 0.3)));
}

TEST(RendererPhysics, SaturatesInsteadOfWrapping) {
  Scene scene;
  addPlane(scene, 0.0, 0.9);
  scene.build();
  LightRig rig;
  rig.lights = {LightSource::distant({0.0, 0.0, 1.0}, 3.0)};
  const GeometryBuffers buffers = renderGeometry(scene, frontCamera(), rig);
  const cv::Mat frame = composeFrame(buffers, rig, {true}, SensorModel{2.0}, 3);
  double lo = 0, hi = 0;
  cv::minMaxLoc(frame.reshape(1), &lo, &hi);
  EXPECT_EQ(lo, 255.0);
  EXPECT_EQ(hi, 255.0);
}

TEST(RendererPhysics, CylinderNormalsAreRadial) {
  Scene scene;
  const Eigen::Vector3d centre(0.1, -0.05, -1.5);
  const Eigen::Matrix3d frame = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  auto cyl = std::make_unique<Cylinder>(centre, frame, 0.2, 0.5);
  cyl->objectId = 2;
  scene.add(std::move(cyl));
  scene.build();
  const PinholeCamera camera = frontCamera();
  LightRig rig;
  rig.lights = {LightSource::distant({0, 0, 1})};
  const GeometryBuffers b = renderGeometry(scene, camera, rig);
  int checked = 0;
  for (int y = 0; y < camera.height(); y += 3) {
    for (int x = 0; x < camera.width(); x += 3) {
      if (b.objectId.at<std::uint8_t>(y, x) != 2) continue;
      const Eigen::Vector3d p = camera.rayDirection(x, y) * b.depth.at<float>(y, x);
      const Eigen::Vector3d axis = frame.col(2);
      const Eigen::Vector3d radial = (p - centre) - axis * axis.dot(p - centre);
      if (std::abs(axis.dot(p - centre)) > 0.49) continue;  // caps
      EXPECT_NEAR(radial.norm(), 0.2, 1e-5);
      const cv::Vec3f n = b.normals.at<cv::Vec3f>(y, x);
      EXPECT_NEAR(Eigen::Vector3d(n[0], n[1], n[2]).dot(radial.normalized()), 1.0, 1e-5);
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

// The shadow of a box on a plane is the convex hull of its vertices moved along -L onto the
// plane; pixels well inside it get no direct light, pixels well outside get E·cos.
TEST(RendererPhysics, CastShadowsFallWhereTheGeometrySays) {
  Scene scene;
  addPlane(scene, 0.0, 0.5);  // z = -2 (front face at z = -1.999)
  const Eigen::Vector3d boxCentre(-0.1, 0.05, -1.8);
  auto box = makeBox(boxCentre, Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                     {0.12, 0.08, 0.05});
  std::vector<Eigen::Vector3d> vertices = box->vertices();
  box->objectId = 2;
  scene.add(std::move(box));
  scene.build();
  const PinholeCamera camera = frontCamera();
  const Eigen::Vector3d l = Eigen::Vector3d(0.6, -0.3, 0.75).normalized();
  LightRig rig;
  rig.lights = {LightSource::distant(l, 0.7)};
  const GeometryBuffers b = renderGeometry(scene, camera, rig);

  const double planeZ = -2.0 + 0.001;
  std::vector<cv::Point2f> shadow;
  for (const Eigen::Vector3d& v : vertices) {
    const double s = (v.z() - planeZ) / l.z();  // move along -L down to the plane
    const auto px = camera.project(v - s * l);
    ASSERT_TRUE(px.has_value());
    shadow.emplace_back(static_cast<float>(px->x()), static_cast<float>(px->y()));
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(shadow, hull);
  int inside = 0, outside = 0;
  for (int y = 0; y < camera.height(); ++y) {
    for (int x = 0; x < camera.width(); ++x) {
      if (b.objectId.at<std::uint8_t>(y, x) != 1) continue;  // the plane, where visible
      const double d = cv::pointPolygonTest(hull, cv::Point2f(x, y), true);
      const float shade = b.shading[0].at<float>(y, x);
      if (d > 1.5) {
        EXPECT_EQ(shade, 0.0f) << x << "," << y;
        ++inside;
      } else if (d < -1.5) {
        EXPECT_NEAR(shade, 0.7 * l.z(), 1e-5) << x << "," << y;
        ++outside;
      }
    }
  }
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 10000);
}

// The live path (static buffers + re-cast dynamic primitives) equals a full render.
TEST(RendererPhysics, LayeredRenderEqualsFullRender) {
  auto addStatic = [](Scene& s) {
    addPlane(s, 10.0, 0.5);
    auto box = makeBox({0.3, 0.0, -1.8}, Eigen::Matrix3d::Identity(), {0.1, 0.3, 0.1});
    box->objectId = 2;
    box->material = Material::plain(0.3, 0.6, 0.4);
    s.add(std::move(box));
  };
  auto addDynamic = [](Scene& s) {
    auto ball = std::make_unique<Sphere>(Eigen::Vector3d(-0.2, 0.1, -1.6), 0.15);
    ball->objectId = 3;
    ball->material = Material::plain(0.7, 0.2, 0.2).textured(Texture::Noise, 0.3, 0.03);
    s.add(std::move(ball));
  };
  Scene full, still, moving;
  addStatic(full);
  addDynamic(full);
  addStatic(still);
  addDynamic(moving);
  full.build(), still.build(), moving.build();
  const PinholeCamera camera = frontCamera();
  LightRig rig;
  rig.lights = {LightSource::distant({-0.5, 0.2, 0.8}, 0.7),
                LightSource::near({0.8, 0.0, 0.0}, {0.0, 0.0, -1.8}, 0.7)};
  const GeometryBuffers expected = renderGeometry(full, camera, rig);
  const GeometryBuffers base = renderGeometry(still, camera, rig);
  const GeometryBuffers layered = renderWithDynamic(still, base, moving, camera, rig);
  EXPECT_EQ(cv::countNonZero(expected.objectId != layered.objectId), 0);
  for (size_t k = 0; k < 2; ++k) {
    cv::Mat diff;
    cv::absdiff(expected.shading[k], layered.shading[k], diff);
    // Shadow rays from a float depth may flip on a handful of grazing pixels.
    EXPECT_LE(cv::countNonZero(diff > 1e-4), 5) << "light " << k + 1;
  }
  cv::Mat nd;
  cv::absdiff(expected.normals.reshape(1), layered.normals.reshape(1), nd);
  double worst = 0;
  cv::minMaxLoc(nd, nullptr, &worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(RendererPhysics, NoiseIsReproducibleFromItsSeed) {
  Scene scene;
  addPlane(scene, 0.0, 0.5);
  scene.build();
  LightRig rig;
  rig.lights = {LightSource::distant({0, 0, 1})};
  const GeometryBuffers b = renderGeometry(scene, frontCamera(), rig);
  const cv::Mat a1 = composeFrame(b, rig, {true}, SensorModel{2.0}, 42);
  const cv::Mat a2 = composeFrame(b, rig, {true}, SensorModel{2.0}, 42);
  const cv::Mat a3 = composeFrame(b, rig, {true}, SensorModel{2.0}, 43);
  EXPECT_EQ(test::differingValues(a1, a2), 0);
  EXPECT_GT(test::differingValues(a1, a3), 1000);
}

}  // namespace
}  // namespace vigil::sim
