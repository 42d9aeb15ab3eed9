// 3D planes (engine/planes) on a Kinect-size cloud (640 x 480 = 307,200 points: a floor, a
// wall, a bench top, 5 mm noise, 5 % clutter), three planes at 0.02 m, against PCL's
// SACSegmentation (RANSAC, plane model, the same 2000-sample cap and distance, coefficients
// optimised) run the same sequential way, the found inliers removed between planes.
#include <benchmark/benchmark.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <random>

#include "vigil/planes/plane_extraction.h"

namespace {

const std::vector<Eigen::Vector3f>& kinectRoom() {
  static const std::vector<Eigen::Vector3f> points = [] {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::normal_distribution<float> noise(0.0f, 0.005f);
    std::vector<Eigen::Vector3f> p;
    p.reserve(640 * 480);
    for (int i = 0; i < 640 * 480; ++i) {
      const float r = u(rng), a = 4.0f * u(rng) - 2.0f, b = u(rng);
      if (r < 0.5f) p.emplace_back(a, -1.2f + noise(rng), -0.8f - 2.7f * b);           // floor
      else if (r < 0.8f) p.emplace_back(a, -1.2f + 2.5f * b, -3.5f + noise(rng));     // wall
      else if (r < 0.95f) p.emplace_back(0.5f * a, -0.75f + noise(rng), -1.5f - 0.5f * b);  // bench top
      else p.emplace_back(a, 2.5f * b - 1.2f, -0.8f - 2.7f * u(rng));                 // clutter
    }
    return p;
  }();
  return points;
}

void BM_Planes(benchmark::State& state) {
  vigil::planes::PlaneOptions o;
  o.maxPlanes = 3;
  o.minInliers = 1000;
  for (auto _ : state) {
    const vigil::planes::PlaneResult r = vigil::planes::extractPlanes(kinectRoom(), o);
    benchmark::DoNotOptimize(r.planes.data());
    if (r.planes.size() != 3) state.SkipWithError("not three planes");
  }
}
BENCHMARK(BM_Planes)->Unit(benchmark::kMillisecond);

void BM_Planes_Baseline(benchmark::State& state) {
  // The cloud in PCL's type once, outside the timing (Vigil's side gets its points as they are).
  auto whole = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const Eigen::Vector3f& p : kinectRoom()) whole->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = whole;
    int found = 0;
    for (int plane = 0; plane < 3; ++plane) {
      pcl::SACSegmentation<pcl::PointXYZ> seg;
      seg.setOptimizeCoefficients(true);
      seg.setModelType(pcl::SACMODEL_PLANE);
      seg.setMethodType(pcl::SAC_RANSAC);
      seg.setMaxIterations(2000);
      seg.setDistanceThreshold(0.02);
      seg.setInputCloud(cloud);
      pcl::PointIndices inliers;
      pcl::ModelCoefficients coefficients;
      seg.segment(inliers, coefficients);
      if (inliers.indices.size() < 1000) break;
      ++found;
      std::vector<char> taken(cloud->size(), 0);
      for (int i : inliers.indices) taken[static_cast<std::size_t>(i)] = 1;
      auto rest = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
      for (std::size_t i = 0; i < cloud->size(); ++i)
        if (!taken[i]) rest->push_back((*cloud)[i]);
      cloud = rest;
    }
    if (found != 3) state.SkipWithError("PCL: not three planes");
  }
}
BENCHMARK(BM_Planes_Baseline)->Unit(benchmark::kMillisecond);

}  // namespace
