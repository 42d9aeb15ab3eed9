#include "manhattan_frame.h"

#include <cmath>

#include <Eigen/Geometry>

namespace vigil::vpdetail {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Eigen::Vector3d ray(const Eigen::Vector3d& V, double f) {
  return Eigen::Vector3d(V.x() / f, V.y() / f, V.z()).normalized();
}

}  // namespace

OrthogonalFrame bestOrthogonalFrame(const std::vector<Eigen::Vector3d>& V, const std::vector<double>& support,
                                    int zenith, const std::vector<double>& focals) {
  OrthogonalFrame best;
  const int n = int(V.size());
  const double orthogonal = std::sin(4.0 * kDeg);
  for (double f : focals) {
    if (!(f > 0) || !std::isfinite(f)) continue;
    std::vector<Eigen::Vector3d> r(n);
    for (int k = 0; k < n; ++k) r[k] = ray(V[k], f);
    std::vector<bool> onHorizon(n, zenith < 0);
    double horizon = 0;
    if (zenith >= 0)
      for (int k = 0; k < n; ++k)
        if (k != zenith && std::abs(r[k].dot(r[zenith])) < orthogonal) onHorizon[k] = true, horizon += support[k];
    OrthogonalFrame here;
    here.focal = f;
    for (int a = 0; a < n; ++a) {
      if (a == zenith || !onHorizon[a]) continue;
      for (int b = a + 1; b < n; ++b) {
        if (b == zenith || !onHorizon[b] || std::abs(r[a].dot(r[b])) >= orthogonal) continue;
        const double s = support[a] + support[b];
        if (s > here.score) here.score = s, here.a = a, here.b = b;
      }
    }
    here.score += horizon;
    if (here.a >= 0 && here.score > best.score) best = here;
  }
  return best;
}

std::vector<double> pairFocals(const std::vector<Eigen::Vector3d>& V, int zenith, double lo, double hi) {
  std::vector<double> out;
  const int n = int(V.size());
  for (int a = 0; a < n; ++a) {
    if (a == zenith || std::abs(V[a].z()) < 1e-12) continue;
    for (int b = a + 1; b < n; ++b) {
      if (b == zenith || std::abs(V[b].z()) < 1e-12) continue;
      const double f2 = -(V[a].head<2>() / V[a].z()).dot(V[b].head<2>() / V[b].z());
      if (f2 > lo * lo && f2 < hi * hi) out.push_back(std::sqrt(f2));
    }
  }
  return out;
}

}  // namespace vigil::vpdetail
