// vigil-cli planes: the 3D planes of a point cloud (PCD, PLY, or a 16-bit depth PNG with the
// camera's intrinsics) by sequential RANSAC (engine/planes), with a PLY coloured by plane.
#ifdef VIGIL_HAVE_PLANES
#include <cmath>

#include "command.h"
#include "option_parsers.h"
#include "quiet_stderr.h"
#include "vigil/core/error.h"
#include "vigil/planes/cloud_io.h"
#include "vigil/planes/plane_extraction.h"
#include "vigil/planes/vp_agreement.h"
#include "vp_file.h"

namespace vigil::cli {
namespace {

class PlanesCommand : public Command {
 public:
  const char* name() const override { return "planes"; }
  const char* description() const override {
    return "3D planes of a point cloud (PCD, PLY, or 16-bit depth PNG with --intrinsics) by sequential RANSAC";
  }
  void define(CLI::App& app) override {
    app.add_option("cloud", cloud_, "Point cloud: .pcd, .ply, or a 16-bit depth .png (millimetres)")->required();
    app.add_option("--intrinsics", intrinsics_, "fx,fy,cx,cy (pixels), for a depth PNG");
    app.add_option("--threshold", options_.threshold, "Inlier distance to the plane, metres (default 0.02)");
    app.add_option("--max-planes", options_.maxPlanes, "At most this many planes, 1..64 (default 8)");
    app.add_option("--min-inliers", options_.minInliers, "A plane with fewer inliers ends the search (default 50)");
    app.add_option("--iterations", options_.maxIterations, "RANSAC samples per plane at most (default 2000)");
    app.add_option("--region-gap", options_.regionGap,
                   "Coplanar parts further apart than this (metres) are separate regions (default 0.1)");
    app.add_option("--normal-cell", options_.normalCell,
                   "Count a point for a plane only if its local normal (from cubes of this size, metres) agrees "
                   "within --normal-angle; 0 = off (default 0)");
    app.add_option("--normal-angle", options_.normalAngleDeg, "With --normal-cell: the largest angle, degrees (default 10)");
    app.add_option("--seed", seed_, "Random seed, 0..4294967295 (default 1)");
    app.add_option("--out", out_, "PLY file of the cloud coloured by plane");
    app.add_option("--vps", vps_,
                   "Check the planes against the colour camera's VPs: a JSON file with \"vps\" and \"K\" "
                   "(a render's truth.json) or \"focal\" (vp --json); prints each floor/wall angle, the camera "
                   "height from the floor, and flags over 2 degrees as VP or calibration suspect");
    app.add_option("--camera", camera_, "With --vps: the colour camera's fx,fy,cx,cy (pixels), if the file has none");
    app.add_option("--depth-offset", offset_,
                   "With --vps: the depth camera's centre in the colour camera's frame, x,y,z metres "
                   "(x right, y up, z backwards; same orientation; default 0,0,0)");
    app.add_flag("--json", json_, "Print JSON");
  }
  int run() override {
    const long long start = nowNanoseconds();
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL, "--seed must lie in 0..4294967295, got " + std::to_string(seed_));
    options_.seed = static_cast<std::uint32_t>(seed_);
    options_.check();  // before a large cloud is read
    std::optional<planes::DepthIntrinsics> k;
    if (!intrinsics_.empty()) k = parseIntrinsics(intrinsics_);
    std::vector<Eigen::Vector3f> points;
    {
      QuietStderr quiet;  // PCL and libpng complain on stderr; the error below is the one line
      points = planes::loadCloud(cloud_, k);
    }
    const planes::PlaneResult result = planes::extractPlanes(points, options_);
    if (!out_.empty()) planes::writeLabelledPly(out_, points, result.labels);
    nlohmann::json list = nlohmann::json::array();
    int onPlanes = 0;
    for (const planes::Plane& p : result.planes) {
      nlohmann::json regions = nlohmann::json::array();
      for (const planes::PlaneRegion& r : p.regions)
        regions.push_back({{"inliers", r.inliers},
                           {"centre", {r.centre.x(), r.centre.y(), r.centre.z()}},
                           {"min", {r.min.x(), r.min.y(), r.min.z()}},
                           {"max", {r.max.x(), r.max.y(), r.max.z()}}});
      list.push_back({{"a", p.a}, {"b", p.b}, {"c", p.c}, {"d", p.d}, {"inliers", p.inliers},
                      {"regions", regions}, {"fragment_points", p.fragmentPoints}});
      onPlanes += p.inliers;
    }
    nlohmann::json out = {{"planes", list},
                                {"points", points.size()},
                                {"unassigned", static_cast<long long>(points.size()) - onPlanes},
                                {"threshold", options_.threshold},
                                {"ms", millisecondsSince(start)}};
    std::optional<planes::VpAgreement> check;
    if (!vps_.empty()) {
      check = vpCheck(result);
      out["vp_check"] = checkJson(*check);
    }
    if (json_) {
      printJson(out);
    } else {
      for (std::size_t i = 0; i < result.planes.size(); ++i) {
        const planes::Plane& p = result.planes[i];
        std::printf("plane %zu: %.4f x %+.4f y %+.4f z %+.4f = 0, %d inliers in %zu region(s)\n", i + 1, p.a, p.b,
                    p.c, p.d, p.inliers, p.regions.size());
      }
      std::printf("%zu points, %d on no plane\n", points.size(), static_cast<int>(points.size()) - onPlanes);
      if (check) printCheck(*check);
    }
    return 0;
  }

 private:
  planes::VpAgreement vpCheck(const planes::PlaneResult& result) const {
    const VpFile file = readVpFile(vps_);
    std::optional<Eigen::Matrix3d> K = file.K;
    if (!camera_.empty()) {
      const planes::DepthIntrinsics k = parseIntrinsics(camera_);
      K = Eigen::Matrix3d();
      *K << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1;
    }
    checkInput(K.has_value(), "--vps " + vps_ + " gives no camera intrinsics (K or focal); add --camera fx,fy,cx,cy");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (!offset_.empty()) {
      const std::vector<double> t = parseNumberList<double>(offset_, "--depth-offset \"" + offset_ + "\" is not x,y,z");
      checkInput(t.size() == 3 && std::abs(t[0]) < 10 && std::abs(t[1]) < 10 && std::abs(t[2]) < 10,
                 "--depth-offset \"" + offset_ + "\" is not x,y,z metres within 10 m");
      pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
    }
    return planes::checkPlanesAgainstVps(result.planes, *K, file.vps, pose);
  }
  static nlohmann::json checkJson(const planes::VpAgreement& c) {
    nlohmann::json angles = nlohmann::json::array();
    for (const planes::PlaneVpAngle& a : c.angles)
      angles.push_back({{"plane", a.plane + 1},
                        {"role", a.role == planes::PlaneRole::Floor ? "floor" : "wall"},
                        {"vp", a.vp >= 0 ? nlohmann::json(a.vp + 1) : nlohmann::json(nullptr)},
                        {"angle_deg", a.angleDeg},
                        {"tilt_deg", a.tiltDeg},
                        {"suspect", a.suspect}});
    auto optional = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
    return {{"angles", angles},
            {"floor", c.floor ? nlohmann::json(*c.floor + 1) : nlohmann::json(nullptr)},
            {"camera_height", optional(c.cameraHeight)},
            {"depth_camera_height", optional(c.depthCameraHeight)},
            {"limit_deg", planes::VpCheckOptions().limitDeg},
            {"suspect", c.suspect}};
  }
  static void printCheck(const planes::VpAgreement& c) {
    for (const planes::PlaneVpAngle& a : c.angles) {
      if (a.role == planes::PlaneRole::Floor)
        std::printf("floor (plane %d) vs vertical VP: %.2f deg%s\n", a.plane + 1, a.angleDeg,
                    a.suspect ? "  VP or calibration suspect" : "");
      else if (a.vp >= 0)
        std::printf("wall (plane %d) vs VP %d: %.2f deg, %.2f deg off vertical%s\n", a.plane + 1, a.vp + 1, a.angleDeg,
                    a.tiltDeg, a.suspect ? "  VP or calibration suspect" : "");
      else
        std::printf("wall (plane %d): %.2f deg off vertical, no horizontal VP%s\n", a.plane + 1, a.tiltDeg,
                    a.suspect ? "  VP or calibration suspect" : "");
    }
    if (c.cameraHeight) std::printf("camera height above the floor: %.3f m\n", *c.cameraHeight);
    else std::printf("no floor plane: no camera height\n");
  }

  std::string vps_, camera_, offset_;
  std::string cloud_, intrinsics_, out_;
  planes::PlaneOptions options_;
  long long seed_ = 1;
  bool json_ = false;
};

std::unique_ptr<Command> makePlanes() { return std::make_unique<PlanesCommand>(); }
const CommandRegistration kRegistered(makePlanes);

}  // namespace
}  // namespace vigil::cli
#endif  // VIGIL_HAVE_PLANES
