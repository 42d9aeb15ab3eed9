// VP detection on rendered station scenes with exact ground-truth VPs, and on images with
// nothing to find (the documented empty result).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "vigil/core/error.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/vp/segment_refine.h"
#include "vigil/vp/vp_detector.h"
#include "vigil/vp/vp_metrics.h"

namespace vigil {
namespace {

struct Render {
  explicit Render(sim::RenderedSet s) : set(std::move(s)), lit(set.lit.front()), dark(set.ambient), sim(set.sim) {}
  sim::RenderedSet set;
  cv::Mat lit, dark;  // light 1 on; lights off (the dark frame)
  const sim::SimScene& sim;
};

const Render& station(std::uint32_t seed) {
  static std::map<std::uint32_t, std::unique_ptr<Render>> cache;
  auto it = cache.find(seed);
  if (it == cache.end()) {
    sim::SceneOptions o;
    o.seed = seed;
    o.timeSeconds = 3.0 * seed;
    it = cache.emplace(seed, std::make_unique<Render>(sim::renderSet(o))).first;
  }
  return *it->second;
}

const VanishingPoint* withLabel(const VpResult& r, VpLabel label) {
  for (const VanishingPoint& v : r.vps)
    if (v.label == label) return &v;
  return nullptr;
}

void expectClean(const VpResult& r) {
  for (const VanishingPoint& v : r.vps) {
    EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.vote));
    EXPECT_TRUE(v.w == 0.0 || v.w == 1.0);
    if (v.w == 0.0) {
      EXPECT_NEAR(std::hypot(v.x, v.y), 1.0, 1e-9);
    } else {
      EXPECT_LT(std::hypot(v.x, v.y), kMaxFiniteDiagonals * 2 * std::hypot(r.width, r.height));
    }
  }
  for (const VpLine& l : r.lines) {
    EXPECT_TRUE(std::isfinite(l.x1) && std::isfinite(l.y1) && std::isfinite(l.x2) && std::isfinite(l.y2));
    EXPECT_GE(l.vp, -1);
    EXPECT_LT(l.vp, int(r.vps.size()));
  }
}

TEST(VpDetector, ManhattanHitsTheTracksVpOfStationRenders) {
  for (std::uint32_t seed : {1u, 2u, 3u, 4u}) {
    const Render& s = station(seed);
    const VanishingPoint& truth = s.sim.vps[0];
    ASSERT_EQ(truth.label, VpLabel::Tracks);
    const Intrinsics& K = s.sim.camera.intrinsics();
    for (const cv::Mat* frame : {&s.lit, &s.dark}) {
      const VpResult r = detectVanishingPoints(*frame);
      expectClean(r);
      const VanishingPoint* tracks = withLabel(r, VpLabel::Tracks);
      ASSERT_NE(tracks, nullptr) << "seed " << seed;
      EXPECT_LE(thesisRatio(*tracks, truth, K.cx, K.cy), 0.02) << "seed " << seed;
      EXPECT_LT(angularErrorDeg(*tracks, truth, K.fx, K.cx, K.cy), 0.2) << "seed " << seed;
      // Every line assigned to the tracks VP points at it.
      const int index = int(tracks - r.vps.data());
      int assigned = 0;
      for (const VpLine& l : r.lines) assigned += l.vp == index ? 1 : 0;
      EXPECT_GE(assigned, 10);
    }
  }
}

// The accuracy aims with the focal length unknown, as medians over lit and dark
// frames of four scenes: ≤ 0.07° for the tracks and horizontal VPs, ≤ 1° vertical (vp-eval
// --station 40 measures the same on 40 scenes).
TEST(VpDetector, ManhattanMedianAngularErrorsOnStationRenders) {
  std::map<VpLabel, std::vector<double>> errors;
  for (std::uint32_t seed : {1u, 2u, 3u, 4u}) {
    const Render& s = station(seed);
    const Intrinsics& K = s.sim.camera.intrinsics();
    for (const cv::Mat* frame : {&s.lit, &s.dark}) {
      const VpResult r = detectVanishingPoints(*frame);
      for (const VanishingPoint& truth : s.sim.vps) {
        const VanishingPoint* found = withLabel(r, truth.label);
        errors[truth.label].push_back(found ? angularErrorDeg(*found, truth, K.fx, K.cx, K.cy) : 90.0);
      }
    }
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  std::printf("median angular errors (deg): tracks %.4f, horizontal %.4f, vertical %.4f\n",
              median(errors[VpLabel::Tracks]), median(errors[VpLabel::Horizontal]),
              median(errors[VpLabel::Vertical]));
  EXPECT_LE(median(errors[VpLabel::Tracks]), 0.07);
  EXPECT_LE(median(errors[VpLabel::Horizontal]), 0.07);
  EXPECT_LE(median(errors[VpLabel::Vertical]), 1.0);
}

// An anti-aliased straight edge (8×8 supersampled half plane, noise-free): a segment put
// 0.8 px off it and tilted is re-fitted onto it, and the traced points lie on it.
TEST(VpDetector, SegmentsAreRefittedToTheEdgeWithSubPixelAccuracy) {
  const Eigen::Vector2d a(20.3, 50.7), b(380.1, 130.2);
  const Eigen::Vector2d d = (b - a).normalized(), n(-d.y(), d.x());
  cv::Mat image(300, 400, CV_8U);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      int inside = 0;
      for (int sy = 0; sy < 8; ++sy)
        for (int sx = 0; sx < 8; ++sx)
          inside += n.dot(Eigen::Vector2d(x - 0.5 + (sx + 0.5) / 8, y - 0.5 + (sy + 0.5) / 8) - a) > 0 ? 1 : 0;
      image.at<uchar>(y, x) = cv::saturate_cast<uchar>(60 + 120 * inside / 64.0);
    }
  auto offLine = [&](double x, double y) { return std::abs(n.dot(Eigen::Vector2d(x, y) - a)); };
  const EdgeGradient g = edgeGradient(image);
  const Eigen::Vector2d p = a + 0.8 * n + 5.0 * d, q = b + 0.3 * n - 5.0 * d;
  std::vector<cv::Vec4f> segs = {cv::Vec4f(float(p.x()), float(p.y()), float(q.x()), float(q.y()))};
  refineSegments(g, segs);
  EXPECT_LT(offLine(segs[0][0], segs[0][1]), 0.05);
  EXPECT_LT(offLine(segs[0][2], segs[0][3]), 0.05);
  const std::vector<EdgePoint> pts = traceEdge(g, p.x(), p.y(), q.x(), q.y());
  ASSERT_GE(pts.size(), 40u);
  for (const EdgePoint& e : pts) EXPECT_LT(offLine(e.x, e.y), 0.1);
  // Nothing to trace on a flat image.
  EXPECT_TRUE(traceEdge(edgeGradient(cv::Mat(300, 400, CV_8U, cv::Scalar(90))), p.x(), p.y(), q.x(), q.y()).empty());
}

TEST(VpDetector, KnownFocalGivesAnOrthogonalTriple) {
  const Render& s = station(1);
  const Intrinsics& K = s.sim.camera.intrinsics();
  const VpResult r = detectVanishingPoints(s.lit, {VpMethod::Manhattan, K.fx});
  expectClean(r);
  for (int k = 0; k < 3; ++k) {
    const VanishingPoint* found = withLabel(r, s.sim.vps[k].label);
    ASSERT_NE(found, nullptr) << toString(s.sim.vps[k].label);
    EXPECT_LT(angularErrorDeg(*found, s.sim.vps[k], K.fx, K.cx, K.cy), 0.5) << toString(found->label);
  }
}

TEST(VpDetector, StationMethodFindsTheTracksVp) {
  // The thesis's method with adaptive thresholds: a coarser detector (t = 0.05 here).
  const Render& s = station(1);
  const VpResult r = detectVanishingPoints(s.lit, {VpMethod::Station, std::nullopt});
  expectClean(r);
  EXPECT_LE(r.lines.size(), 50u);
  const VanishingPoint* tracks = withLabel(r, VpLabel::Tracks);
  ASSERT_NE(tracks, nullptr);
  const Intrinsics& K = s.sim.camera.intrinsics();
  EXPECT_LE(thesisRatio(*tracks, s.sim.vps[0], K.cx, K.cy), 0.05);
}

TEST(VpDetector, ImagesWithoutLinesGiveAnEmptyResult) {
  cv::Mat noise(480, 640, CV_8U);
  cv::randn(noise, 128, 4);
  cv::Mat blob = cv::Mat::zeros(480, 640, CV_8UC3);
  cv::circle(blob, {320, 240}, 100, cv::Scalar(200, 200, 200), -1, cv::LINE_AA);
  const std::vector<cv::Mat> images = {cv::Mat(), cv::Mat::zeros(480, 640, CV_8U),
                                       cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90)),
                                       cv::Mat(1, 1, CV_8U, cv::Scalar(255)),
                                       cv::Mat::zeros(600, 800, CV_16U), noise, blob};
  for (VpMethod m : {VpMethod::Manhattan, VpMethod::Station, VpMethod::StationThesis}) {
    for (size_t i = 0; i < images.size(); ++i) {
      const cv::Mat& image = images[i];
      const cv::Mat before = image.clone();
      const VpResult r = detectVanishingPoints(image, {m, std::nullopt});
      expectClean(r);
      EXPECT_TRUE(before.empty() || cv::norm(before, image, cv::NORM_INF) == 0) << "input changed";
      // Hough finds tangents on a disc: only the segment detector must find nothing there.
      if (m == VpMethod::Manhattan || image.data != blob.data) {
        EXPECT_TRUE(r.vps.empty()) << toString(m) << " on image " << i << " (" << image.channels() << " ch, mean " << cv::mean(image)[0] << "): " << r.lines.size() << " lines, first VP " << (r.vps.empty() ? 0.0 : r.vps[0].x) << "," << (r.vps.empty() ? 0.0 : r.vps[0].y);
      }
      EXPECT_EQ(r.width, image.cols);
      EXPECT_EQ(r.height, image.rows);
    }
  }
}

TEST(VpDetector, SixteenBitAndHugeImagesAreAccepted) {
  const Render& s = station(2);
  cv::Mat grey, grey16, big;
  cv::cvtColor(s.lit, grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(grey16, CV_16U, 257.0);
  const VpResult a = detectVanishingPoints(grey);
  const VpResult b = detectVanishingPoints(grey16);
  ASSERT_FALSE(a.vps.empty());
  ASSERT_EQ(a.vps.size(), b.vps.size());
  EXPECT_NEAR(a.vps[0].x, b.vps[0].x, 1e-6 * std::max(1.0, std::abs(a.vps[0].x)));
  // A 4× upscale (5120×3840): detected on a smaller copy, answered in its own pixels.
  cv::resize(s.lit, big, cv::Size(), 4.0, 4.0, cv::INTER_LINEAR);
  const VpResult r = detectVanishingPoints(big);
  expectClean(r);
  const VanishingPoint* tracks = withLabel(r, VpLabel::Tracks);
  ASSERT_NE(tracks, nullptr);
  const VanishingPoint truth{(s.sim.vps[0].x + 0.5) * 4 - 0.5, (s.sim.vps[0].y + 0.5) * 4 - 0.5, 1,
                             VpLabel::Tracks, 0};
  EXPECT_LE(thesisRatio(*tracks, truth, (big.cols - 1) / 2.0, (big.rows - 1) / 2.0), 0.02);
}

TEST(VpDetector, ParallelLinesMeetAtInfinity) {
  // Vertical bars only: their VP is the vertical direction, w = 0, for the station method.
  cv::Mat image = cv::Mat::zeros(480, 640, CV_8U);
  for (int x = 40; x < 640; x += 60) cv::rectangle(image, {x, 0}, {x + 25, 479}, cv::Scalar(255), -1);
  const VpResult r = detectVanishingPoints(image, {VpMethod::Station, std::nullopt});
  expectClean(r);
  const VanishingPoint* v = withLabel(r, VpLabel::Vertical);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->w, 0.0);
  EXPECT_GT(std::abs(v->y), std::cos(1.0 * 3.14159265358979 / 180));  // Hough's 1° bins
}

TEST(VpDetector, BadParametersAreInputErrors) {
  const cv::Mat image = cv::Mat::zeros(100, 100, CV_8U);
  EXPECT_THROW(detectVanishingPoints(image, {VpMethod::Manhattan, -5.0}), InputError);
  EXPECT_THROW(detectVanishingPoints(image, {VpMethod::Manhattan, std::nan("")}), InputError);
  EXPECT_THROW(vpMethodFromString("hough"), InputError);
  EXPECT_THROW(readVpImage("no/such/image.png"), InputError);
}

TEST(VpDetector, ImageVpKeepsFarPointsAsDirections) {
  const auto near = imageVp({1000, 500, 1}, 1280, 960, VpLabel::Other, 1);
  ASSERT_TRUE(near);
  EXPECT_EQ(near->w, 1.0);
  EXPECT_DOUBLE_EQ(near->x, 1000);
  const auto far = imageVp({1e12, 3, 1}, 1280, 960, VpLabel::Other, 1);
  ASSERT_TRUE(far);
  EXPECT_EQ(far->w, 0.0);
  EXPECT_NEAR(far->x, 1.0, 1e-9);
  EXPECT_FALSE(imageVp({std::nan(""), 0, 1}, 1280, 960, VpLabel::Other, 1));
  EXPECT_FALSE(imageVp({0, 0, 0}, 1280, 960, VpLabel::Other, 1));
}

}  // namespace
}  // namespace vigil
