#include "vigil/segment/colour_histogram.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "vigil/core/error.h"

namespace vigil::segment {

namespace {

const char* depthName(int depth) {
  switch (depth) {
    case CV_8U: return "8-bit";
    case CV_8S: return "8-bit signed";
    case CV_16U: return "16-bit";
    case CV_16S: return "16-bit signed";
    case CV_32S: return "32-bit integer";
    case CV_32F: return "32-bit float";
    case CV_64F: return "64-bit float";
    default: return "unsupported";
  }
}

struct BinSums {
  std::uint32_t n;
  std::uint32_t b, g, r;  // sums of the bits below the bin (value & mask)
  std::uint64_t sq;       // sum of their squares
};

}  // namespace

cv::Mat toBgr8(const cv::Mat& image, const char* what) {
  checkInput(!image.empty(), std::string(what) + " is empty");
  checkInput(image.depth() == CV_8U,
             std::string(what) + " is " + depthName(image.depth()) +
                 " per channel; segmentation needs 8-bit images (convert it to 8-bit first)");
  switch (image.channels()) {
    case 3: return image;
    case 1: {
      cv::Mat bgr;
      cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
      return bgr;
    }
    case 4: {
      cv::Mat bgr;
      cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
      return bgr;
    }
    default:
      throw InputError(std::string(what) + " has " + std::to_string(image.channels()) +
                       " channels; segmentation needs grey, BGR or BGRA");
  }
}

namespace {

// The bins of one histogram pass, kept per thread between calls: a fresh 6 MB table (bits =
// 6) costs more in page faults than the whole pass over a 1280x960 frame. Every bin is back
// to zero when a pass ends (compaction clears the occupied ones).
std::vector<BinSums>& binWorkspace(std::size_t binCount) {
  thread_local std::vector<BinSums> bins;
  if (bins.size() < binCount) bins.assign(binCount, BinSums{0, 0, 0, 0, 0});
  return bins;
}

// The pass over the pixels with the bin shifts known at compile time.
template <int kBits>
void accumulateBins(const cv::Mat& bgr, BinSums* bins) {
  constexpr int kShift = 8 - kBits;
  constexpr std::uint32_t kMask = (1u << kShift) - 1u;
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x, p += 3) {
      const std::uint32_t b = p[0], g = p[1], r = p[2];
      const std::uint32_t key = ((b >> kShift) << (2 * kBits)) | ((g >> kShift) << kBits) | (r >> kShift);
      const std::uint32_t lb = b & kMask, lg = g & kMask, lr = r & kMask;
      BinSums& s = bins[key];
      s.n += 1;
      s.b += lb;
      s.g += lg;
      s.r += lr;
      s.sq += lb * lb + lg * lg + lr * lr;
    }
  }
}

}  // namespace

ColourHistogram buildColourHistogram(const cv::Mat& image, int bits) {
  checkInput(bits >= 4 && bits <= 7,
             "histogram bits must lie in 4..7, got " + std::to_string(bits));
  const cv::Mat bgr = toBgr8(image);
  const int shift = 8 - bits;
  const std::size_t binCount = std::size_t{1} << (3 * bits);
  std::vector<BinSums>& bins = binWorkspace(binCount);
  switch (bits) {
    case 4: accumulateBins<4>(bgr, bins.data()); break;
    case 5: accumulateBins<5>(bgr, bins.data()); break;
    case 6: accumulateBins<6>(bgr, bins.data()); break;
    default: accumulateBins<7>(bgr, bins.data()); break;
  }

  ColourHistogram h;
  h.bits = bits;
  h.totalWeight = static_cast<double>(bgr.total());
  for (std::size_t key = 0; key < binCount; ++key) {
    BinSums& s = bins[key];
    if (s.n == 0) continue;
    const double n = s.n;
    const float base = static_cast<float>(1u << shift);
    const float qb = static_cast<float>(key >> (2 * bits));
    const float qg = static_cast<float>((key >> bits) & ((1u << bits) - 1u));
    const float qr = static_cast<float>(key & ((1u << bits) - 1u));
    h.colours.emplace_back(static_cast<float>(qb * base + s.b / n),
                           static_cast<float>(qg * base + s.g / n),
                           static_cast<float>(qr * base + s.r / n));
    h.weights.push_back(n);
    h.scatter.push_back(std::max(0.0, static_cast<double>(s.sq) -
                                          (double(s.b) * s.b + double(s.g) * s.g + double(s.r) * s.r) / n));
    h.keys.push_back(static_cast<std::uint32_t>(key));
    s = BinSums{0, 0, 0, 0, 0};
  }
  const std::uint32_t mask = (1u << shift) - 1u;
  if (h.size() > kExactColourLimit) return h;
  std::vector<std::int32_t> compact(binCount, -1);
  for (int i = 0; i < h.size(); ++i) compact[h.keys[static_cast<std::size_t>(i)]] = i;

  // Few colours: count the exact colours inside the occupied bins (at most 2^(3*shift) each).
  const std::uint32_t sub = 1u << (3 * shift);
  std::vector<std::uint32_t> exact(static_cast<std::size_t>(h.size()) * sub, 0);
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x, p += 3) {
      const std::uint32_t b = p[0], g = p[1], r = p[2];
      const std::uint32_t key = ((b >> shift) << (2 * bits)) | ((g >> shift) << bits) | (r >> shift);
      const std::uint32_t low = ((b & mask) << (2 * shift)) | ((g & mask) << shift) | (r & mask);
      exact[static_cast<std::size_t>(compact[key]) * sub + low] += 1;
    }
  }
  std::size_t distinct = 0;
  for (std::uint32_t n : exact) distinct += n > 0;
  if (distinct > static_cast<std::size_t>(kExactColourLimit)) return h;
  ColourHistogram e;
  e.bits = bits;
  e.exact = true;
  e.totalWeight = h.totalWeight;
  for (int i = 0; i < h.size(); ++i) {
    const std::uint32_t key = h.keys[static_cast<std::size_t>(i)];
    const std::uint32_t qb = key >> (2 * bits), qg = (key >> bits) & ((1u << bits) - 1u),
                        qr = key & ((1u << bits) - 1u);
    for (std::uint32_t low = 0; low < sub; ++low) {
      const std::uint32_t n = exact[static_cast<std::size_t>(i) * sub + low];
      if (n == 0) continue;
      const std::uint32_t b = (qb << shift) | (low >> (2 * shift));
      const std::uint32_t g = (qg << shift) | ((low >> shift) & mask);
      const std::uint32_t r = (qr << shift) | (low & mask);
      e.colours.emplace_back(static_cast<float>(b), static_cast<float>(g), static_cast<float>(r));
      e.weights.push_back(n);
      e.scatter.push_back(0.0);
      e.keys.push_back((b << 16) | (g << 8) | r);
    }
  }
  return e;
}

}  // namespace vigil::segment
