// Planes on depth: three planes of a simulated station depth frame (640 × 480 Kinect-class,
// as the depth source delivers it) and of PCL's two real clouds (the path in
// VIGIL_PLANES_DATA, default ../shared/data/planes; skipped when absent), each run also
// checking the largest plane against PCL's SACSegmentation (data README: within 0.1° and
// 2 mm); loading a 320,000-point binary PCD against PCL's own loader.
#include <benchmark/benchmark.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "vigil/hw/sim/depth_bench.h"
#include "vigil/planes/cloud_io.h"
#include "vigil/planes/plane_extraction.h"

namespace {

using vigil::planes::PlaneOptions;

PlaneOptions threePlanes() {
  PlaneOptions o;
  o.maxPlanes = 3;
  o.minInliers = 1000;
  o.threshold = 0.02;
  o.maxIterations = 2000;
  return o;
}

void BM_PlanesStationDepth(benchmark::State& state) {
  static const std::vector<Eigen::Vector3f> points = vigil::sim::depthCasePoints(vigil::sim::makeDepthCase("station", 1));
  for (auto _ : state) {
    const auto r = vigil::planes::extractPlanes(points, threePlanes());
    benchmark::DoNotOptimize(r.planes.data());
    if (r.planes.size() < 2) state.SkipWithError("the station frame gave fewer than two planes");
  }
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_PlanesStationDepth)->Unit(benchmark::kMillisecond);

std::string dataFile(const std::string& name) {
  const char* env = std::getenv("VIGIL_PLANES_DATA");
  return (std::filesystem::path(env ? env : "../shared/data/planes") / name).string();
}

// PCL's largest plane (data README, -thresh 0.02 -max_it 2000), as (n, d) up to sign.
struct Reference {
  const char* file;
  double a, b, c, d;
};
const Reference kClouds[] = {{"table_scene_mug_stereo_textured.pcd", 0.0161, -0.8380, -0.5454, 0.5282},
                             {"office1.pcd", 0.0, 0.0, 1.0, -5.05}};

void BM_PlanesRealCloud(benchmark::State& state) {
  const Reference& ref = kClouds[state.range(0)];
  const std::string path = dataFile(ref.file);
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("no " + path + " (set VIGIL_PLANES_DATA)").c_str());
    for (auto _ : state) {
    }
    return;
  }
  const std::vector<Eigen::Vector3f> points = vigil::planes::loadCloud(path);
  double angle = 0, offset = 0;
  for (auto _ : state) {
    const auto r = vigil::planes::extractPlanes(points, threePlanes());
    benchmark::DoNotOptimize(r.planes.data());
    const auto& p = r.planes.at(0);
    const Eigen::Vector3d n(p.a, p.b, p.c), m = Eigen::Vector3d(ref.a, ref.b, ref.c).normalized();
    const double s = n.dot(m) < 0 ? -1.0 : 1.0;
    angle = std::acos(std::min(1.0, s * n.dot(m))) * 180.0 / M_PI;
    offset = std::abs(s * p.d - ref.d);
  }
  state.counters["largest_vs_pcl_deg"] = angle;
  state.counters["largest_vs_pcl_mm"] = 1000.0 * offset;
  if (angle > 0.1 || offset > 0.002) state.SkipWithError("the largest plane differs from PCL's by more than 0.1 deg / 2 mm");
  state.SetLabel(ref.file);
}
BENCHMARK(BM_PlanesRealCloud)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// 320,000 points (x y z float), binary, written once.
const std::string& binaryPcd() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() / "vigil_bench_320k.pcd").string();
    pcl::PointCloud<pcl::PointXYZ> cloud;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    for (int i = 0; i < 320000; ++i) cloud.push_back(pcl::PointXYZ(u(rng), u(rng), u(rng) - 3.0f));
    pcl::io::savePCDFileBinary(p, cloud);
    return p;
  }();
  return path;
}

void BM_LoadBinaryPcd320k(benchmark::State& state) {
  for (auto _ : state) {
    const std::vector<Eigen::Vector3f> points = vigil::planes::loadCloud(binaryPcd());
    if (points.size() != 320000) state.SkipWithError("not 320,000 points");
    benchmark::DoNotOptimize(points.data());
  }
}
BENCHMARK(BM_LoadBinaryPcd320k)->Unit(benchmark::kMillisecond);

void BM_LoadBinaryPcd320k_Baseline(benchmark::State& state) {
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::io::loadPCDFile(binaryPcd(), cloud);
    benchmark::DoNotOptimize(cloud.points.data());
  }
}
BENCHMARK(BM_LoadBinaryPcd320k_Baseline)->Unit(benchmark::kMillisecond);

}  // namespace
