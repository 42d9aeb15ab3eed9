// The FCM pixel passes' bin keys (engine/segment/pixel_codes.h, private): the SSSE3 and AVX2
// paths give exactly the plain code's keys and low parts, at every bin size they serve and
// for every row length (the vector loops' tails), whatever this machine would pick itself.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "pixel_codes.h"

namespace {

using namespace vigil::segment::detail;

template <int kBits, bool kLows>
void expectSameAsPlain(void (*path)(const std::uint8_t*, int, std::uint32_t*, std::uint32_t*)) {
  std::mt19937 rng(kBits * 2 + kLows);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int n : {1, 3, 4, 5, 7, 8, 9, 10, 15, 16, 17, 31, 33, 640, 1279}) {
    std::vector<std::uint8_t> row(3 * static_cast<std::size_t>(n));
    for (auto& b : row) b = static_cast<std::uint8_t>(byte(rng));
    row[0] = 255, row[row.size() - 1] = 0;  // extremes in the first and last pixel
    std::vector<std::uint32_t> keys(n), lows(n), plainKeys(n), plainLows(n);
    // Without low parts the passes give no array for them (a null pointer).
    path(row.data(), n, keys.data(), kLows ? lows.data() : nullptr);
    binKeysPlain<kBits, kLows>(row.data(), n, plainKeys.data(), plainLows.data());
    EXPECT_EQ(keys, plainKeys) << kBits << " bits, " << n << " pixels";
    if (kLows) EXPECT_EQ(lows, plainLows) << kBits << " bits, " << n << " pixels";
  }
}

template <int kBits>
void checkBits() {
#ifdef VIGIL_SEGMENT_SSSE3
  if (hasSsse3()) {
    expectSameAsPlain<kBits, true>(&binKeysSsse3<kBits, true>);
    expectSameAsPlain<kBits, false>(&binKeysSsse3<kBits, false>);
  }
  if (hasAvx2()) {
    expectSameAsPlain<kBits, true>(&binKeysAvx2<kBits, true>);
    expectSameAsPlain<kBits, false>(&binKeysAvx2<kBits, false>);
  }
#endif
  // The dispatcher, whatever it picks here, with and without low parts.
  expectSameAsPlain<kBits, true>(&binKeys<kBits, true>);
  expectSameAsPlain<kBits, false>(&binKeys<kBits, false>);
}

TEST(PixelCodes, VectorPathsGiveThePlainKeysAndLowParts) {
  checkBits<4>();
  checkBits<5>();
  checkBits<6>();
  expectSameAsPlain<7, true>(&binKeys<7, true>);
#ifdef VIGIL_SEGMENT_SSSE3
  if (!hasSsse3()) GTEST_SKIP() << "this CPU has no SSSE3: only the plain code was checked";
#else
  GTEST_SKIP() << "no x86 vector code in this build: only the plain code was checked";
#endif
}

}  // namespace
