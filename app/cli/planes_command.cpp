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
    const nlohmann::json out = {{"planes", list},
                                {"points", points.size()},
                                {"unassigned", static_cast<long long>(points.size()) - onPlanes},
                                {"threshold", options_.threshold},
                                {"ms", millisecondsSince(start)}};
    if (json_) {
      printJson(out);
    } else {
      for (std::size_t i = 0; i < result.planes.size(); ++i) {
        const planes::Plane& p = result.planes[i];
        std::printf("plane %zu: %.4f x %+.4f y %+.4f z %+.4f = 0, %d inliers in %zu region(s)\n", i + 1, p.a, p.b,
                    p.c, p.d, p.inliers, p.regions.size());
      }
      std::printf("%zu points, %d on no plane\n", points.size(), static_cast<int>(points.size()) - onPlanes);
    }
    return 0;
  }

 private:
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
