#include "vigil/segment/colour_histogram.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "pixel_codes.h"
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

// The sums of one bin packed in 64 bits so that a pixel costs one add: its count, the sums
// of the bits below the bin (value & m) per channel, and of their squares. A bin whose
// count reaches 2^(n-1) (n bits of count field; one bit test per pixel) is flushed to a
// spill record (a bin of a flat image region fills up every 512 pixels at 6 bits).
template <int kBits>
struct PackedBin {
  static constexpr int kShift = 8 - kBits;
  static constexpr std::uint32_t kLowMax = (1u << kShift) - 1u;
  static constexpr int width(std::uint32_t v) { return v == 0 ? 0 : 1 + width(v >> 1); }
  static constexpr int kSquareBits = width(3 * kLowMax * kLowMax);
  static constexpr int kCountBits = (64 - 3 * kShift - kSquareBits) / 5;
  static constexpr int kSumBits = kCountBits + kShift;
  static constexpr std::uint64_t kCountMask = (std::uint64_t{1} << kCountBits) - 1u;
  static constexpr std::uint64_t kCountTop = std::uint64_t{1} << (kCountBits - 1);  // full
  static constexpr std::uint64_t kSumMask = (std::uint64_t{1} << kSumBits) - 1u;
  static constexpr int kB = kCountBits, kG = kB + kSumBits, kR = kG + kSumBits, kSq = kR + kSumBits;
  static_assert(kSq + kCountBits + kSquareBits <= 64, "the fields must fit 64 bits");

  // What one pixel adds, by its low code (BinLayout::kLowMask).
  static std::uint64_t increment(std::uint32_t low) {
    const std::uint64_t b = low >> (2 * kShift), g = (low >> kShift) & kLowMax, r = low & kLowMax;
    return 1u | b << kB | g << kG | r << kR | (b * b + g * g + r * r) << kSq;
  }
};

// Unpacked sums of a bin (spill records and the final totals).
struct BinTotals {
  std::uint32_t key;
  std::uint64_t n, b, g, r, sq;
};

template <int kBits>
BinTotals unpack(std::uint32_t key, std::uint64_t word) {
  using P = PackedBin<kBits>;
  return {key, word & P::kCountMask, (word >> P::kB) & P::kSumMask, (word >> P::kG) & P::kSumMask,
          (word >> P::kR) & P::kSumMask, word >> P::kSq};
}

// The packed bins, kept per thread between calls: a fresh table (2 MB at 6 bits) costs more
// in page faults than the pass over a 1280x960 frame. Every bin is back to zero when a call
// ends (the compaction clears the occupied ones; a failure clears them all).
std::vector<std::uint64_t>& binWorkspace(std::size_t binCount) {
  thread_local std::vector<std::uint64_t> bins;
  if (bins.size() < binCount) bins.assign(binCount, 0);
  return bins;
}

// The pass over the pixels with the bin shifts known at compile time; returns the spill
// records of bins that filled up.
template <int kBits>
std::vector<BinTotals> accumulateBins(const cv::Mat& bgr, std::uint64_t* bins) {
  using P = PackedBin<kBits>;
  using L = detail::BinLayout<kBits>;
  std::uint64_t increment[L::kLowMask + 1];
  for (std::uint32_t low = 0; low <= L::kLowMask; ++low) increment[low] = P::increment(low);
  std::vector<BinTotals> spill;
  constexpr int kChunk = 256;
  std::uint32_t keys[kChunk], lows[kChunk];
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* row = bgr.ptr<std::uint8_t>(y);
    for (int x0 = 0; x0 < bgr.cols; x0 += kChunk) {
      const int n = std::min(kChunk, bgr.cols - x0);
      detail::binKeys<kBits, true>(row + 3 * x0, n, keys, lows);
#pragma GCC unroll 4
      for (int i = 0; i < n; ++i) {
        const std::uint64_t word = bins[keys[i]] + increment[lows[i]];
        bins[keys[i]] = word;
        if (word & P::kCountTop) {  // rare
          spill.push_back(unpack<kBits>(keys[i], word));
          bins[keys[i]] = 0;
        }
      }
    }
  }
  return spill;
}

// The occupied bins in key order with their spill records added; clears the bins.
template <int kBits>
std::vector<BinTotals> collectBins(std::uint64_t* bins, std::vector<BinTotals> spill) {
  std::sort(spill.begin(), spill.end(), [](const BinTotals& a, const BinTotals& b) { return a.key < b.key; });
  std::vector<BinTotals> totals;
  std::size_t next = 0;
  const std::uint32_t binCount = 1u << (3 * kBits);
  std::uint32_t nextSpill = spill.empty() ? binCount : spill[0].key;
  for (std::uint32_t key = 0; key < binCount; ++key) {
    if (key % 8 == 0 && (nextSpill < key || nextSpill >= key + 8)) {  // skip 8 empty bins at once
      std::uint64_t any = 0;
      for (std::uint32_t j = 0; j < 8; ++j) any |= bins[key + j];
      if (any == 0) {
        key += 7;
        continue;
      }
    }
    const std::uint64_t word = bins[key];
    if (word == 0 && key != nextSpill) continue;
    BinTotals t = unpack<kBits>(key, word);
    bins[key] = 0;
    for (; next < spill.size() && spill[next].key == key; ++next)
      t.n += spill[next].n, t.b += spill[next].b, t.g += spill[next].g, t.r += spill[next].r, t.sq += spill[next].sq;
    nextSpill = next < spill.size() ? spill[next].key : binCount;
    totals.push_back(t);
  }
  return totals;
}

template <int kBits>
std::vector<BinTotals> binTotals(const cv::Mat& bgr) {
  std::vector<std::uint64_t>& bins = binWorkspace(std::size_t{1} << (3 * kBits));
  try {
    return collectBins<kBits>(bins.data(), accumulateBins<kBits>(bgr, bins.data()));
  } catch (...) {
    std::fill(bins.begin(), bins.end(), 0);
    throw;
  }
}

}  // namespace

ColourHistogram buildColourHistogram(const cv::Mat& image, int bits) {
  checkInput(bits >= 4 && bits <= 7,
             "histogram bits must lie in 4..7, got " + std::to_string(bits));
  const cv::Mat bgr = toBgr8(image);
  const int shift = 8 - bits;
  const std::size_t binCount = std::size_t{1} << (3 * bits);
  std::vector<BinTotals> totals;
  switch (bits) {
    case 4: totals = binTotals<4>(bgr); break;
    case 5: totals = binTotals<5>(bgr); break;
    case 6: totals = binTotals<6>(bgr); break;
    default: totals = binTotals<7>(bgr); break;
  }

  ColourHistogram h;
  h.bits = bits;
  h.totalWeight = static_cast<double>(bgr.total());
  h.colours.reserve(totals.size());
  h.weights.reserve(totals.size());
  h.scatter.reserve(totals.size());
  h.keys.reserve(totals.size());
  const float base = static_cast<float>(1u << shift);
  for (const BinTotals& s : totals) {
    const double n = static_cast<double>(s.n);
    const float qb = static_cast<float>(s.key >> (2 * bits));
    const float qg = static_cast<float>((s.key >> bits) & ((1u << bits) - 1u));
    const float qr = static_cast<float>(s.key & ((1u << bits) - 1u));
    h.colours.emplace_back(static_cast<float>(qb * base + s.b / n),
                           static_cast<float>(qg * base + s.g / n),
                           static_cast<float>(qr * base + s.r / n));
    h.weights.push_back(n);
    h.scatter.push_back(std::max(0.0, static_cast<double>(s.sq) -
                                          (double(s.b) * s.b + double(s.g) * s.g + double(s.r) * s.r) / n));
    h.keys.push_back(s.key);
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
