#pragma once
// Synthetic images of k flat colour regions plus Gaussian sensor noise, with exact truth,
// for the FCM tests and benchmarks. Regions are the cells of an additively weighted Voronoi
// diagram of random sites (sizes vary, every region >= minShare of the pixels); colours are
// random in [25, 230]^3 at least minSeparation apart (Euclidean, grey levels).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

namespace vigil::test {

struct SyntheticRegions {
  cv::Mat image;                   // CV_8UC3
  cv::Mat truth;                   // CV_8U region index per pixel
  std::vector<cv::Vec3d> colours;  // BGR of each region (noise-free)
  std::vector<double> share;       // fraction of pixels
};

inline SyntheticRegions makeRegions(int width, int height, int regions, double noiseSigma,
                                    std::uint32_t seed, double minSeparation = 60.0,
                                    double minShare = 0.03) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SyntheticRegions s;
  while (static_cast<int>(s.colours.size()) < regions) {
    const cv::Vec3d c(25 + 205 * unit(rng), 25 + 205 * unit(rng), 25 + 205 * unit(rng));
    bool ok = true;
    for (const cv::Vec3d& o : s.colours) ok = ok && cv::norm(c - o) >= minSeparation;
    if (ok) s.colours.push_back(c);
  }
  for (;;) {
    std::vector<cv::Point2d> sites;
    std::vector<double> bias;
    for (int k = 0; k < regions; ++k) {
      sites.emplace_back(unit(rng) * width, unit(rng) * height);
      bias.push_back(unit(rng) * 0.25 * std::min(width, height));
    }
    s.truth.create(height, width, CV_8U);
    std::vector<double> count(static_cast<std::size_t>(regions), 0.0);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        int best = 0;
        double bestD = 1e300;
        for (int k = 0; k < regions; ++k) {
          const double d = std::hypot(x - sites[static_cast<std::size_t>(k)].x, y - sites[static_cast<std::size_t>(k)].y) -
                           bias[static_cast<std::size_t>(k)];
          if (d < bestD) bestD = d, best = k;
        }
        s.truth.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(best);
        count[static_cast<std::size_t>(best)] += 1;
      }
    const double total = static_cast<double>(width) * height;
    if (*std::min_element(count.begin(), count.end()) >= minShare * total) {
      for (double c : count) s.share.push_back(c / total);
      break;
    }
  }
  std::normal_distribution<double> noise(0.0, noiseSigma);
  s.image.create(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const cv::Vec3d& c = s.colours[s.truth.at<std::uint8_t>(y, x)];
      cv::Vec3b& p = s.image.at<cv::Vec3b>(y, x);
      for (int ch = 0; ch < 3; ++ch)
        p[ch] = static_cast<std::uint8_t>(std::clamp(std::lround(c[ch] + noise(rng)), 0L, 255L));
    }
  return s;
}

// Plain per-pixel fuzzy C-means (the definition, no histogram), from given centres, with the
// same stopping rule as the engine: max_i |v_i(t) - v_i(t-1)| / max(|v_i(t)|, 1) < eps.
struct PlainFcm {
  std::vector<cv::Vec3d> centres;
  int iterations = 0;
  double objective = 0.0;
};

inline PlainFcm plainPerPixelFcm(const cv::Mat& bgr, std::vector<cv::Vec3d> v, double m,
                                 double eps, int maxIterations) {
  const std::size_t c = v.size();
  const double e = 1.0 / (m - 1.0);
  std::vector<double> d(c), u(c);
  PlainFcm out;
  auto pass = [&](std::vector<cv::Vec3d>* next) {
    std::vector<cv::Vec3d> num(c, cv::Vec3d(0, 0, 0));
    std::vector<double> den(c, 0.0);
    double objective = 0.0;
    for (int y = 0; y < bgr.rows; ++y) {
      const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
      for (int x = 0; x < bgr.cols; ++x) {
        const cv::Vec3d px(row[x][0], row[x][1], row[x][2]);
        int zeros = 0;
        for (std::size_t i = 0; i < c; ++i) {
          const cv::Vec3d diff = px - v[i];
          d[i] = diff.dot(diff);
          zeros += d[i] < 1e-12;
        }
        for (std::size_t i = 0; i < c; ++i) {
          if (zeros > 0) {
            u[i] = d[i] < 1e-12 ? 1.0 / zeros : 0.0;
          } else {
            double s = 0.0;
            for (std::size_t j = 0; j < c; ++j) s += std::pow(d[i] / d[j], e);
            u[i] = 1.0 / s;
          }
          const double um = std::pow(u[i], m);
          num[i] += um * px;
          den[i] += um;
          objective += um * d[i];
        }
      }
    }
    if (next)
      for (std::size_t i = 0; i < c; ++i) (*next)[i] = den[i] > 0 ? num[i] / den[i] : v[i];
    return objective;
  };
  for (int it = 1; it <= maxIterations; ++it) {
    std::vector<cv::Vec3d> next(c);
    pass(&next);
    double change = 0.0;
    for (std::size_t i = 0; i < c; ++i)
      change = std::max(change, cv::norm(next[i] - v[i]) / std::max(cv::norm(next[i]), 1.0));
    v = next;
    out.iterations = it;
    if (change < eps) break;
  }
  out.objective = pass(nullptr);
  out.centres = v;
  return out;
}

}  // namespace vigil::test
