#pragma once
// Internal to engine/vp: the search for the scene's orthogonal frame among the VP candidates
// of the manhattan detector, over candidate focal lengths. A frame is a pair of VPs that are
// orthogonal given the focal length (and both orthogonal to the zenith when there is one);
// its score is the pair's support plus the support of every VP on the zenith's horizon
// (Atlanta world), so that the focal length is chosen by how much of the scene it explains,
// not by the first pair that gives one.
#include <Eigen/Core>
#include <vector>

namespace vigil::vpdetail {

struct OrthogonalFrame {
  double focal = 0;
  int a = -1, b = -1;  // the pair, indices into the candidates; -1: none
  double score = 0;
};

// V: candidates, homogeneous in centred pixels; support: their support; zenith: an index or -1.
OrthogonalFrame bestOrthogonalFrame(const std::vector<Eigen::Vector3d>& V, const std::vector<double>& support,
                                    int zenith, const std::vector<double>& focals);

// Focal lengths within [lo, hi] that make two finite candidates (neither the zenith)
// orthogonal: f² = −(a − c)·(b − c) with the principal point c at the centre.
std::vector<double> pairFocals(const std::vector<Eigen::Vector3d>& V, int zenith, double lo, double hi);

}  // namespace vigil::vpdetail
