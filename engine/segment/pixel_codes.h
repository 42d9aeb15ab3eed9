#pragma once
// Private to engine/segment: the bin of every pixel of a BGR row, shared by the two pixel
// passes (histogram, labels): its key (b>>s)<<2k | (g>>s)<<k | (r>>s) of colour_histogram.h
// and its low part (b&m)<<2s | (g&m)<<s | (r&m), the colour's place inside the bin (k = bits,
// s = 8 - bits, m = 2^s - 1). AVX2 or SSSE3 (checked at run time) do eight or four pixels per
// step; plain code on other machines and for 7 bits (whose multipliers do not fit the bytes).

#include <cstdint>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define VIGIL_SEGMENT_SSSE3 1
#include <immintrin.h>
#endif

namespace vigil::segment::detail {

template <int kBits>
struct BinLayout {
  static constexpr int kShift = 8 - kBits;
  static constexpr std::uint32_t kLowMask = (1u << (3 * kShift)) - 1u;  // largest low part
  static constexpr std::uint32_t kChannelLow = (1u << kShift) - 1u;      // m
  static constexpr std::uint32_t key(std::uint32_t b, std::uint32_t g, std::uint32_t r) {
    return ((b >> kShift) << (2 * kBits)) | ((g >> kShift) << kBits) | (r >> kShift);
  }
  static constexpr std::uint32_t low(std::uint32_t b, std::uint32_t g, std::uint32_t r) {
    return ((b & kChannelLow) << (2 * kShift)) | ((g & kChannelLow) << kShift) | (r & kChannelLow);
  }
};

template <int kBits, bool kLows>
inline void binKeysPlain(const std::uint8_t* p, int n, std::uint32_t* keys, std::uint32_t* lows) {
  for (int x = 0; x < n; ++x, p += 3) {
    keys[x] = BinLayout<kBits>::key(p[0], p[1], p[2]);
    if constexpr (kLows) lows[x] = BinLayout<kBits>::low(p[0], p[1], p[2]);
  }
}

#ifdef VIGIL_SEGMENT_SSSE3
// Four pixels per 16-byte load (12 bytes used): pshufb puts each pixel in a 32-bit lane as
// r | g << 8 | b << 16; the high and low bits of the three bytes are then packed with two
// multiply-adds each (pmaddubsw: r + 2^k g and b; pmaddwd: + 2^2k b).
template <int kBits, bool kLows>
__attribute__((target("ssse3"))) void binKeysSsse3(const std::uint8_t* p, int n, std::uint32_t* keys,
                                                   std::uint32_t* lows) {
  static_assert(kBits >= 4 && kBits <= 6, "the multipliers must fit signed bytes");
  constexpr int kShift = 8 - kBits;
  const __m128i order = _mm_setr_epi8(2, 1, 0, -1, 5, 4, 3, -1, 8, 7, 6, -1, 11, 10, 9, -1);
  const __m128i high = _mm_set1_epi32(static_cast<int>(((1u << kBits) - 1u) * 0x010101u));
  const __m128i low = _mm_set1_epi32(static_cast<int>(((1u << kShift) - 1u) * 0x010101u));
  const __m128i highPairs = _mm_set1_epi32(1 | (1 << kBits) << 8 | 1 << 16);
  const __m128i highWords = _mm_set1_epi32(1 | (1 << (2 * kBits)) << 16);
  const __m128i lowPairs = _mm_set1_epi32(1 | (1 << kShift) << 8 | 1 << 16);
  const __m128i lowWords = _mm_set1_epi32(1 | (1 << (2 * kShift)) << 16);
  int x = 0;
  for (; 3 * x + 16 <= 3 * n; x += 4) {  // the load reads 4 bytes beyond the 4 pixels
    const __m128i v = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 3 * x)), order);
    const __m128i hi = _mm_and_si128(_mm_srli_epi32(v, kShift), high);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(keys + x), _mm_madd_epi16(_mm_maddubs_epi16(hi, highPairs), highWords));
    if constexpr (kLows)
      _mm_storeu_si128(reinterpret_cast<__m128i*>(lows + x),
                       _mm_madd_epi16(_mm_maddubs_epi16(_mm_and_si128(v, low), lowPairs), lowWords));
  }
  binKeysPlain<kBits, kLows>(p + 3 * x, n - x, keys + x, kLows ? lows + x : nullptr);  // (no offset on null)
}

// The same eight pixels per step: the two 128-bit halves hold pixels 0-3 and 4-7.
template <int kBits, bool kLows>
__attribute__((target("avx2"))) void binKeysAvx2(const std::uint8_t* p, int n, std::uint32_t* keys,
                                                 std::uint32_t* lows) {
  static_assert(kBits >= 4 && kBits <= 6, "the multipliers must fit signed bytes");
  constexpr int kShift = 8 - kBits;
  const __m256i order = _mm256_setr_epi8(2, 1, 0, -1, 5, 4, 3, -1, 8, 7, 6, -1, 11, 10, 9, -1,
                                         2, 1, 0, -1, 5, 4, 3, -1, 8, 7, 6, -1, 11, 10, 9, -1);
  const __m256i high = _mm256_set1_epi32(static_cast<int>(((1u << kBits) - 1u) * 0x010101u));
  const __m256i low = _mm256_set1_epi32(static_cast<int>(((1u << kShift) - 1u) * 0x010101u));
  const __m256i highPairs = _mm256_set1_epi32(1 | (1 << kBits) << 8 | 1 << 16);
  const __m256i highWords = _mm256_set1_epi32(1 | (1 << (2 * kBits)) << 16);
  const __m256i lowPairs = _mm256_set1_epi32(1 | (1 << kShift) << 8 | 1 << 16);
  const __m256i lowWords = _mm256_set1_epi32(1 | (1 << (2 * kShift)) << 16);
  int x = 0;
  for (; 3 * x + 28 <= 3 * n; x += 8) {  // the second load reads 4 bytes beyond the 8 pixels
    const __m128i first = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 3 * x));
    const __m128i second = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 3 * x + 12));
    const __m256i v = _mm256_shuffle_epi8(_mm256_inserti128_si256(_mm256_castsi128_si256(first), second, 1), order);
    const __m256i hi = _mm256_and_si256(_mm256_srli_epi32(v, kShift), high);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(keys + x),
                        _mm256_madd_epi16(_mm256_maddubs_epi16(hi, highPairs), highWords));
    if constexpr (kLows)
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(lows + x),
                          _mm256_madd_epi16(_mm256_maddubs_epi16(_mm256_and_si256(v, low), lowPairs), lowWords));
  }
  binKeysSsse3<kBits, kLows>(p + 3 * x, n - x, keys + x, kLows ? lows + x : nullptr);
}

inline bool hasSsse3() {
  static const bool yes = (__builtin_cpu_init(), __builtin_cpu_supports("ssse3") != 0);
  return yes;
}
inline bool hasAvx2() {
  static const bool yes = (__builtin_cpu_init(), __builtin_cpu_supports("avx2") != 0);
  return yes;
}
#endif

// Bin keys (and, when kLows, low parts) of the n pixels of a BGR row p.
template <int kBits, bool kLows>
inline void binKeys(const std::uint8_t* p, int n, std::uint32_t* keys, std::uint32_t* lows) {
#ifdef VIGIL_SEGMENT_SSSE3
  if constexpr (kBits <= 6) {
    if (hasAvx2()) return binKeysAvx2<kBits, kLows>(p, n, keys, lows);
    if (hasSsse3()) return binKeysSsse3<kBits, kLows>(p, n, keys, lows);
  }
#endif
  binKeysPlain<kBits, kLows>(p, n, keys, lows);
}

}  // namespace vigil::segment::detail
