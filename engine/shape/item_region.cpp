#include "vigil/shape/item_region.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "vigil/core/error.h"
#include "vigil/core/parallel_tasks.h"

namespace vigil {
namespace {

// The items Vigil analyses (the thesis's shapes, blades, folded umbrellas) are bars: a band
// of nearly constant colour, lit by the lights, that crosses the operator's rectangle and
// differs from what lies on both sides of it (clothing, wall, board). The search scores oriented bands through the rectangle's middle
// on a reduced feature image: for every axis angle the features are rotated so the axis is
// vertical and band / side-strip statistics come from integral images.
constexpr int kSmallSize = 64;       // the rectangle's longer side in the reduced image (px)
constexpr double kAngleStep = 6.0;   // coarse angle step (degrees), then refined by 1° (±3)
constexpr size_t kScoredPlanes = 4;  // B, G, R, texture: the planes the contrast is scored on
constexpr size_t kTexturePlane = 3;  // its index among the feature planes
// A band's score is its contrast with its sides over its own variance plus this floor. The
// floor keeps a near-uniform sliver (the lit middle of a cylinder) from winning on uniformity
// alone; a larger one let a big, contrasted region that contains the item (the torso behind a
// held umbrella) beat the uniform item itself.
constexpr double kVarianceFloor = 0.008;
// Texture is measured in grey levels (fraction of full scale): below this spread, a patch's
// texture is noise, and its differences must not be magnified into contrast.
constexpr double kTextureSpreadFloor = 0.01;

struct Planes {
  std::vector<cv::Mat> f;  // CV_32F features, normalised to unit spread
  cv::Mat coverage;        // CV_32F 1 inside the patch
};

struct Bar {
  double angleDeg = 0.0, cross = 0.0, halfWidth = 0.0;  // reduced-image units
  double score = -1.0;
  std::vector<double> inside, left, right;  // feature means
};

// Robust spread (1.4826 × median absolute deviation) of a plane, with a floor. From every
// second pixel of every second row: the same statistic within its noise, a quarter of the
// selection work (it was a tenth of a rectangle's classification time).
double spread(const cv::Mat& p) {
  std::vector<float> v;
  v.reserve(static_cast<size_t>((p.rows + 1) / 2) * ((p.cols + 1) / 2));
  for (int y = 0; y < p.rows; y += 2) {
    const float* row = p.ptr<float>(y);
    for (int x = 0; x < p.cols; x += 2) v.push_back(row[x]);
  }
  if (v.empty()) return 1.0;
  auto median = [](std::vector<float>& a) {
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    return a[a.size() / 2];
  };
  const float m = median(v);
  for (float& x : v) x = std::abs(x - m);
  return std::max(1.4826 * median(v), 0.02);
}

// The same statistic for a plane made from one channel of an 8-bit image (the colour planes):
// the subsample's values are one float per byte value, so a 256-bin histogram gives the median
// and the median absolute deviation without sorting (same pixels, same values as spread()).
double spreadOfByteChannel(const cv::Mat& colour8, int channel, const cv::Mat& plane) {
  std::array<int, 256> count{};
  std::array<float, 256> value{};
  int n = 0;
  for (int y = 0; y < plane.rows; y += 2) {
    const cv::Vec3b* c = colour8.ptr<cv::Vec3b>(y);
    const float* p = plane.ptr<float>(y);
    for (int x = 0; x < plane.cols; x += 2, ++n) {
      const int k = c[x][channel];
      if (count[k]++ == 0) value[k] = p[x];
    }
  }
  if (n == 0) return 1.0;
  const int rank = n / 2;  // the element nth_element(begin + size / 2) picks
  int below = 0, km = 0;
  while (below + count[km] <= rank) below += count[km++];
  const float m = value[km];
  std::array<std::pair<float, int>, 256> dev;
  int used = 0;
  for (int k = 0; k < 256; ++k)
    if (count[k] > 0) dev[used++] = {std::abs(value[k] - m), count[k]};
  std::sort(dev.begin(), dev.begin() + used);
  below = 0;
  int i = 0;
  while (below + dev[i].second <= rank) below += dev[i++].second;
  return std::max(1.4826 * dev[i].first, 0.02);
}

// The colour features per pixel of the patch: colour (BGR of `colour`) and texture, each
// divided by its spread. They need no normals: a caller computes them while the normals are
// solved.
std::vector<cv::Mat> colourPlanes(const cv::Mat& colour) {
  std::vector<cv::Mat> planes;
  cv::Mat c;
  colour.convertTo(c, CV_32FC3, 1.0 / 255.0);
  cv::split(c, planes);
  // Texture: the local detail of the grey level. Clothing and boards are often patterned where
  // the items (blades, folded umbrellas) are plain, when their colours are alike.
  cv::Mat grey, smooth, detail;
  cv::cvtColor(c, grey, cv::COLOR_BGR2GRAY);
  // A 3×3 neighbourhood, so the measure spreads a pixel beyond an outline at most; the
  // reduction to the search's grid averages it over each cell.
  cv::blur(grey, smooth, cv::Size(3, 3));
  cv::absdiff(grey, smooth, detail);
  planes.push_back(detail);
  for (int k = 0; k < 3; ++k) planes[k] /= spreadOfByteChannel(colour, k, planes[k]);
  planes[3] /= std::max(spread(planes[3]), kTextureSpreadFloor);
  return planes;
}

// The features the normals give: albedo relative to the patch's typical albedo (divided by
// its spread) and validity (shadowed or dark pixels are 0).
std::vector<cv::Mat> normalPlanes(const NormalMap& normals) {
  cv::Mat albedo = normals.albedo.clone();
  double hi = 0.0;
  cv::minMaxLoc(albedo, nullptr, &hi);
  if (hi > 0.0) albedo /= hi;
  albedo /= spread(albedo);  // continuous values
  // Pixels in one light's attached shadow carry the item (a prism's facet turned away from a
  // light, a cylinder's edges): they count as valid, as the solver completed them.
  // Validity is binary: its "spread" is meaningless, it weighs as one unit of contrast.
  cv::Mat valid;
  const cv::Mat covered = normals.completed.empty() ? normals.mask : (normals.mask | normals.completed);
  covered.convertTo(valid, CV_32F, 1.0 / 255.0);
  return {albedo, valid};
}

// The size of the reduced image the bar search runs on, and its scale.
double searchScale(const cv::Rect& roi) {
  return std::min(1.0, kSmallSize / static_cast<double>(std::max(roi.width, roi.height)));
}

cv::Size searchSize(const cv::Size& patch, double scale) {
  return {std::max(1, cvRound(patch.width * scale)), std::max(1, cvRound(patch.height * scale))};
}

// The planes area-averaged to the search's grid in one resize of them as one multi-channel
// image (the same sums per channel as a resize of each plane).
std::vector<cv::Mat> reduced(const std::vector<cv::Mat>& full, const cv::Size& small) {
  cv::Mat merged, r;
  cv::merge(full, merged);
  cv::resize(merged, r, small, 0, 0, cv::INTER_AREA);
  std::vector<cv::Mat> out;
  cv::split(r, out);
  return out;
}

// Chord half-length of a line through the centre of a box of half sizes (hx, hy) at angle θ
// from the vertical.
double chord(double hx, double hy, double thetaDeg) {
  const double t = thetaDeg * M_PI / 180.0;
  const double s = std::abs(std::sin(t)), c = std::abs(std::cos(t));
  return std::min(s > 1e-6 ? hx / s : 1e300, c > 1e-6 ? hy / c : 1e300);
}

// Rotation mapping the reduced patch so the axis at thetaDeg is vertical, about `centre`, into
// a square of side `side` (inverse map: source = A · dest + b).
cv::Mat rotationMap(double thetaDeg, const cv::Point2d& centre, int side) {
  const double t = thetaDeg * M_PI / 180.0;
  const double ct = std::cos(t), st = std::sin(t);
  // Columns: the across direction (cos θ, −sin θ) and down the axis (sin θ, cos θ).
  const double h = side / 2.0;
  cv::Mat m = (cv::Mat_<double>(2, 3) << ct, st, centre.x - ct * h - st * h, -st, ct,
               centre.y + st * h - ct * h);
  return m;
}

class BarSearch {
 public:
  BarSearch(const Planes& planes, const cv::Rect2d& roi) : roi_(roi) {
    side_ = static_cast<int>(std::ceil(std::hypot(planes.coverage.cols, planes.coverage.rows))) + 2;
    centre_ = cv::Point2d(roi.x + roi.width / 2.0, roi.y + roi.height / 2.0);
    // One multi-channel image (coverage first, then the features): one warp and one integral
    // per angle instead of one per plane.
    std::vector<cv::Mat> all{planes.coverage};
    all.insert(all.end(), planes.f.begin(), planes.f.end());
    cv::merge(all, merged_);
    n_ = planes.f.size();
  }

  Bar search() const {
    std::vector<double> coarse;
    for (double a = -90.0; a < 90.0; a += kAngleStep) coarse.push_back(a);
    const Bar best = bestOf(coarse, Bar());
    std::vector<double> fine;
    for (double d : {-3.0, -2.0, -1.0, 1.0, 2.0, 3.0}) fine.push_back(best.angleDeg + d);
    return bestOf(fine, best);
  }

 private:
  static constexpr size_t kMaxPlanes = 8;
  struct Sums {
    double cov = 0.0;
    std::array<double, kMaxPlanes> s{}, q{};
  };

  // One angle's rotated window and its integral images.
  struct Window {
    cv::Rect rect;  // in the rotated square
    cv::Mat warped, sum, sq;
  };

  // The best band over `angles`, better than `best`: each angle is scored on its own (at once,
  // in parallel), then taken in order, so the choice is one pass's (the first of equal scores).
  Bar bestOf(const std::vector<double>& angles, Bar best) const {
    std::vector<Bar> perAngle(angles.size());
    const int n = static_cast<int>(angles.size());
    runTasks(n, [&](int i) { perAngle[static_cast<size_t>(i)] = bestAt(angles[static_cast<size_t>(i)]); });
    for (Bar& b : perAngle)
      if (b.score > best.score) best = std::move(b);
    return best;
  }

  // Sums over [x0, x1) × [y0, y1) of the rotated square (clamped to it), read from the
  // integral images of the window that was warped.
  Sums box(const Window& w, int x0, int x1, int y0, int y1) const {
    Sums r;
    x0 = std::clamp(x0, 0, side_) - w.rect.x, x1 = std::clamp(x1, 0, side_) - w.rect.x;
    y0 = std::clamp(y0, 0, side_) - w.rect.y, y1 = std::clamp(y1, 0, side_) - w.rect.y;
    if (x1 <= x0 || y1 <= y0) return r;
    const int cn = static_cast<int>(n_) + 1;
    const double* s0 = w.sum.ptr<double>(y0);
    const double* s1 = w.sum.ptr<double>(y1);
    const double* q0 = w.sq.ptr<double>(y0);
    const double* q1 = w.sq.ptr<double>(y1);
    auto at = [&](const double* a, const double* b, int k) {
      return b[x1 * cn + k] - a[x1 * cn + k] - b[x0 * cn + k] + a[x0 * cn + k];
    };
    r.cov = at(s0, s1, 0);
    for (size_t k = 0; k < n_; ++k) r.s[k] = at(s0, s1, static_cast<int>(k) + 1);
    for (size_t k = 0; k < kScoredPlanes; ++k) r.q[k] = at(q0, q1, static_cast<int>(k) + 1);
    return r;
  }

  // The best band at one angle (score -1: none).
  Bar bestAt(double angleDeg) const {
    Bar best;
    Window w;
    // The item's bounding box is the rectangle less its margin (10–25 % a side): its chord
    // along the axis bounds the band's length; the middle 70 % of it is scored, away from
    // handles and hands at the ends.
    const double hx = roi_.width / 2.0 / 1.35, hy = roi_.height / 2.0 / 1.35;
    const double halfLen = std::max(2.0, 0.7 * chord(hx, hy, angleDeg));
    // Band widths up to the box's extent across the axis at this angle (for the smallest
    // margin, 10 %), and at most half the item's length: bars are elongated, and a fat band
    // across a bar would otherwise tie with the bar itself.
    const double maxHalfWidth =
        std::min(chord(roi_.width / 2.0 / 1.2, roi_.height / 2.0 / 1.2, angleDeg + 90.0),
                 std::max(1.5, 0.5 * chord(hx, hy, angleDeg)));
    const int shiftRange = static_cast<int>(0.1 * std::max(roi_.width, roi_.height));
    // Rounded down: rounded up, a band could fill the whole rectangle (a region behind the item
    // that runs out of it, like the torso behind a held umbrella).
    const int maxHw = std::max(1, static_cast<int>(std::floor(maxHalfWidth)));
    const int c = side_ / 2, gap = 1;
    const int y0 = static_cast<int>(std::round(c - halfLen)), y1 = static_cast<int>(std::round(c + halfLen));

    // Only the window the boxes below read is rotated (a fraction of the whole square): the
    // widest band at the largest shift with its side strip, over the scored length.
    const int reach = shiftRange + maxHw + gap + std::max(2, maxHw / 2 + 1);
    const int wx0 = std::clamp(c - reach, 0, side_), wx1 = std::clamp(c + reach, 0, side_);
    const int wy0 = std::clamp(y0, 0, side_), wy1 = std::clamp(y1, 0, side_);
    if (wx1 <= wx0 || wy1 <= wy0) return best;
    w.rect = cv::Rect(wx0, wy0, wx1 - wx0, wy1 - wy0);
    cv::Mat map = rotationMap(angleDeg, centre_, side_);
    // Destination (u, v) of the window is (u + wx0, v + wy0) of the square.
    map.at<double>(0, 2) += map.at<double>(0, 0) * wx0 + map.at<double>(0, 1) * wy0;
    map.at<double>(1, 2) += map.at<double>(1, 0) * wx0 + map.at<double>(1, 1) * wy0;
    cv::warpAffine(merged_, w.warped, map, w.rect.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   cv::BORDER_CONSTANT, 0.0);
    cv::integral(w.warped, w.sum, w.sq, CV_64F, CV_64F);

    const size_t n = n_;
    for (int shift = -shiftRange; shift <= shiftRange; ++shift) {
      for (int hw = 1; hw <= maxHw; ++hw) {
        const int bx0 = c + shift - hw, bx1 = c + shift + hw;
        const int strip = std::max(2, hw / 2 + 1);
        const Sums in = box(w, bx0, bx1, y0, y1);
        const Sums l = box(w, bx0 - gap - strip, bx0 - gap, y0, y1);
        const Sums r = box(w, bx1 + gap, bx1 + gap + strip, y0, y1);
        const double area = (bx1 - bx0) * double(y1 - y0), stripArea = strip * double(y1 - y0);
        if (in.cov < 0.9 * area || l.cov < 0.5 * stripArea || r.cov < 0.5 * stripArea) continue;
        // Contrast with the weaker side over the band's own spread. Only colour and texture are
        // scored: albedo and validity change inside a lit cylinder (attached shadows at its edges)
        // and made slivers of it win; a band mostly in shadow is rejected outright.
        double vi = 0.0, dl = 0.0, dr = 0.0;
        for (size_t k = 0; k < kScoredPlanes; ++k) {
          const double mi = in.s[k] / in.cov, ml = l.s[k] / l.cov, mr = r.s[k] / r.cov;
          vi += std::max(0.0, in.q[k] / in.cov - mi * mi);
          dl += (mi - ml) * (mi - ml);
          dr += (mi - mr) * (mi - mr);
        }
        // The item is measured: a band mostly in shadow is a shadow (validity is the last plane).
        if (in.s[n - 1] < 0.6 * in.cov) continue;
        const double score = std::sqrt(std::min(dl, dr) / (vi + kVarianceFloor));
        if (score <= best.score) continue;
        best.score = score;
        best.angleDeg = angleDeg;
        best.cross = shift;
        best.halfWidth = hw;
        best.inside.assign(n, 0.0), best.left.assign(n, 0.0), best.right.assign(n, 0.0);
        for (size_t k = 0; k < n; ++k) {
          best.inside[k] = in.s[k] / in.cov;
          best.left[k] = l.s[k] / l.cov;
          best.right[k] = r.s[k] / r.cov;
        }
      }
    }
    return best;
  }

  cv::Rect2d roi_;
  int side_ = 0;
  cv::Point2d centre_;
  cv::Mat merged_;  // CV_32FC(1 + planes): coverage, then the features
  size_t n_ = 0;
};

// The connected component of mask with the most pixels near `centre`.
cv::Mat centralComponent(const cv::Mat& mask, const cv::Point2d& centre, double diag) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  if (n <= 1) return mask.clone();
  int best = 1;
  double bestScore = -1.0;
  for (int i = 1; i < n; ++i) {
    const double area = stats.at<int>(i, cv::CC_STAT_AREA);
    const double d = std::hypot(centroids.at<double>(i, 0) - centre.x, centroids.at<double>(i, 1) - centre.y);
    const double score = area / (1.0 + 4.0 * d / diag);
    if (score > bestScore) bestScore = score, best = i;
  }
  return labels == best;
}

double wrapAngle(double theta) {
  while (theta > 90.0) theta -= 180.0;
  while (theta <= -90.0) theta += 180.0;
  return theta;
}

// Axis (degrees from the vertical, counter-clockwise), from the mask's second moments.
bool momentAxis(const cv::Mat& mask, cv::Point2d& centre, double& theta) {
  const cv::Moments m = cv::moments(mask, true);
  if (m.m00 < 3) return false;
  centre = cv::Point2d(m.m10 / m.m00, m.m01 / m.m00);
  const double phi = 0.5 * std::atan2(2.0 * m.mu11, m.mu20 - m.mu02);  // major axis from image +x
  theta = wrapAngle(std::atan2(-std::cos(phi), -std::sin(phi)) * 180.0 / M_PI);
  return true;
}

// Extent of a bar-like mask along its axis, slice by slice (1 px slices across the axis):
// width and centre offset are the medians over the slices, robust to blobs at the ends.
// With trim, only the longest run of slices whose width and centre agree with the medians is
// kept (gaps of a few pixels bridged).
struct SliceExtent {
  cv::Mat mask;
  double length = 0.0, width = 0.0, offset = 0.0;
};

SliceExtent sliceExtent(const cv::Mat& mask, const cv::Point2d& centre, double thetaDeg, bool trim) {
  const double t = thetaDeg * M_PI / 180.0;
  const cv::Point2d along(-std::sin(t), -std::cos(t)), across(std::cos(t), -std::sin(t));
  const int reach = static_cast<int>(std::ceil(std::hypot(mask.cols, mask.rows)));
  std::vector<int> count(2 * reach + 1, 0);
  std::vector<double> lo(2 * reach + 1, 1e300), hi(2 * reach + 1, -1e300);
  std::vector<cv::Point> pts;
  std::vector<int> bins;
  const cv::Rect bounds = cv::boundingRect(mask);  // the mask's pixels, in the same order
  for (int y = bounds.y; y < bounds.br().y; ++y)
    for (int x = bounds.x; x < bounds.br().x; ++x)
      if (mask.at<std::uint8_t>(y, x)) {
        const cv::Point2d d(x - centre.x, y - centre.y);
        const int b = std::clamp(static_cast<int>(std::lround(d.dot(along))), -reach, reach) + reach;
        ++count[b];
        lo[b] = std::min(lo[b], d.dot(across)), hi[b] = std::max(hi[b], d.dot(across));
        pts.emplace_back(x, y), bins.push_back(b);
      }
  SliceExtent e;
  std::vector<double> widths, centres;
  for (size_t b = 0; b < count.size(); ++b)
    if (count[b] > 0) widths.push_back(hi[b] - lo[b] + 1.0), centres.push_back(0.5 * (lo[b] + hi[b]));
  if (widths.empty()) {
    e.mask = mask.clone();
    return e;
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double w = median(widths), c = median(centres);
  std::vector<bool> keep(count.size(), false);
  for (size_t b = 0; b < count.size(); ++b)
    keep[b] = count[b] > 0 && (!trim || (std::abs(hi[b] - lo[b] + 1.0 - w) <= 0.3 * w + 1.0 &&
                                          std::abs(0.5 * (lo[b] + hi[b]) - c) <= 0.3 * w + 1.0));
  int first = 0, final = -1;  // the kept run with the most slices
  if (trim) {
    const int gap = std::max(3, static_cast<int>(0.1 * w));
    int bestSlices = 0;
    for (size_t b = 0; b < keep.size();) {
      if (!keep[b]) { ++b; continue; }
      size_t end = b, last = b;
      int slices = 0;
      while (end < keep.size() && end - last <= static_cast<size_t>(gap)) {
        if (keep[end]) last = end, ++slices;
        ++end;
      }
      if (slices > bestSlices) bestSlices = slices, first = static_cast<int>(b), final = static_cast<int>(last);
      b = last + 1;
    }
  } else {
    first = 0, final = static_cast<int>(count.size()) - 1;
  }
  e.mask = cv::Mat::zeros(mask.size(), CV_8U);
  std::vector<double> keptWidths, keptCentres;
  int begin = -1, last = -1;
  for (int b = first; b <= final; ++b) {
    if (!keep[b]) continue;
    keptWidths.push_back(hi[b] - lo[b] + 1.0), keptCentres.push_back(0.5 * (lo[b] + hi[b]));
    if (begin < 0) begin = b;
    last = b;
  }
  for (size_t i = 0; i < pts.size(); ++i)
    if (bins[i] >= first && bins[i] <= final && keep[bins[i]]) e.mask.at<std::uint8_t>(pts[i]) = 255;
  if (keptWidths.empty()) {
    e.mask = mask.clone();
    e.width = w, e.offset = c, e.length = 1.0;
    return e;
  }
  e.width = median(keptWidths);
  e.offset = median(keptCentres);
  e.length = last - begin + 1.0;
  return e;
}

}  // namespace

ItemColour itemColour(const cv::Mat& colour, const cv::Rect& roi) {
  checkInput(!colour.empty() && colour.type() == CV_8UC3, "item search needs an 8-bit BGR patch");
  const cv::Rect patch(0, 0, colour.cols, colour.rows);
  checkInput(roi.width >= 8 && roi.height >= 8 && (roi & patch) == roi,
             "the rectangle must lie inside the patch and be at least 8×8");
  ItemColour c;
  c.colour = colour;
  c.roi = roi;
  c.planes = colourPlanes(colour);
  c.reduced = reduced(c.planes, searchSize(colour.size(), searchScale(roi)));
  return c;
}

ItemRegion findItem(const cv::Mat& colour, const NormalMap& normals, const cv::Rect& roi) {
  return findItem(itemColour(colour, roi), normals);
}

ItemRegion findItem(const ItemColour& found, const NormalMap& normals) {
  const cv::Mat& colour = found.colour;
  const cv::Rect& roi = found.roi;
  checkInput(!colour.empty() && found.planes.size() == kScoredPlanes,
             "item search needs the colour features of a patch (itemColour)");
  checkInput(normals.mask.size() == colour.size(), "normal map and colour patch differ in size");
  const cv::Rect patch(0, 0, colour.cols, colour.rows);
  ItemRegion item;
  item.roi = roi;

  // The bar search on the reduced features: colour, texture, then the normals' planes.
  const double scale = searchScale(roi);
  const cv::Size small = searchSize(colour.size(), scale);
  std::vector<cv::Mat> full = found.planes;
  const std::vector<cv::Mat> fromNormals = normalPlanes(normals);
  full.insert(full.end(), fromNormals.begin(), fromNormals.end());
  Planes planes;
  planes.f = found.reduced;
  for (const cv::Mat& p : reduced(fromNormals, small)) planes.f.push_back(p);
  planes.coverage = cv::Mat::ones(small, CV_32F);
  const cv::Rect2d smallRoi(roi.x * scale, roi.y * scale, roi.width * scale, roi.height * scale);
  const Bar bar = BarSearch(planes, smallRoi).search();

  cv::Mat fg = cv::Mat::zeros(colour.size(), CV_8U);
  const cv::Point2d roiCentre(roi.x + roi.width / 2.0, roi.y + roi.height / 2.0);
  if (bar.score > 0.0) {
    // Full resolution: the pixels of a band a little wider than the bar, along the rectangle's
    // chord, whose features are nearer the bar's than either side's.
    const double t = bar.angleDeg * M_PI / 180.0;
    const cv::Point2d along(-std::sin(t), -std::cos(t)), across(std::cos(t), -std::sin(t));
    const double cross = bar.cross / scale, half = (bar.halfWidth + 1.5) / scale;
    const double halfLen = chord(roi.width / 2.0, roi.height / 2.0, bar.angleDeg);
    for (int y = roi.y; y < roi.br().y; ++y) {
      for (int x = roi.x; x < roi.br().x; ++x) {
        const cv::Point2d d(x - roiCentre.x, y - roiCentre.y);
        if (std::abs(d.dot(across) - cross) > half || std::abs(d.dot(along)) > halfLen) continue;
        double di = 0.0, dl = 0.0, dr = 0.0;
        for (size_t k = 0; k < full.size(); ++k) {
          // Texture is a neighbourhood's measure: at the item's outline it holds the
          // background's, and would eat the item's edges (a narrow blade by a third).
          if (k == kTexturePlane) continue;
          const double v = full[k].at<float>(y, x);
          di += (v - bar.inside[k]) * (v - bar.inside[k]);
          dl += (v - bar.left[k]) * (v - bar.left[k]);
          dr += (v - bar.right[k]) * (v - bar.right[k]);
        }
        if (di < dl && di < dr) fg.at<std::uint8_t>(y, x) = 255;
      }
    }
    // The band's pixels lie inside the rectangle, and the opening and closing reach at most 3 px
    // beyond what they are given: they and the component search run on the rectangle grown by
    // 4 px, with the same result as on the whole patch.
    const cv::Rect work = cv::Rect(roi.x - 4, roi.y - 4, roi.width + 8, roi.height + 8) & patch;
    cv::Mat band = fg(work).clone();
    cv::morphologyEx(band, band, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    cv::morphologyEx(band, band, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
    const cv::Point2d barCentre = roiCentre + across * cross - cv::Point2d(work.tl());
    if (cv::countNonZero(band) > 0) band = centralComponent(band, barCentre, std::hypot(roi.width, roi.height));
    band.copyTo(fg(work));
    item.axisAngleDeg = bar.angleDeg;
  }
  const double roiArea = roi.area();
  const int count = cv::countNonZero(fg);
  if (count < 0.02 * roiArea || count > 0.92 * roiArea) {
    // No bar stands out: the rectangle's inner part (its margin removed).
    item.fallback = true;
    fg = cv::Mat::zeros(colour.size(), CV_8U);
    const int mx = roi.width * 15 / 100, my = roi.height * 15 / 100;
    fg(cv::Rect(roi.x + mx, roi.y + my, roi.width - 2 * mx, roi.height - 2 * my)).setTo(255);
  }
  cv::Point2d centre;
  double theta = 0.0;
  if (!momentAxis(fg, centre, theta)) {
    item.mask = fg;
    item.centre = roiCentre;
    item.axisAngleDeg = roi.height >= roi.width ? 0.0 : 90.0;
    item.length = std::max(roi.width, roi.height);
    item.width = std::min(roi.width, roi.height);
    return item;
  }
  if (item.fallback) item.axisAngleDeg = theta;
  // Hands, handles and bits of clothing at the ends are not the bar: keep the longest run of
  // slices as wide as the bar, then refine the axis on what is left.
  SliceExtent e = sliceExtent(fg, centre, item.axisAngleDeg, !item.fallback);
  if (momentAxis(e.mask, centre, theta) && std::abs(wrapAngle(theta - item.axisAngleDeg)) < 5.0) {
    item.axisAngleDeg = theta;
    e = sliceExtent(e.mask, centre, theta, false);
  }
  item.mask = e.mask;
  item.centre = centre;
  item.length = e.length;
  item.width = e.width;
  item.crossOffset = e.offset;
  return item;
}

}  // namespace vigil
