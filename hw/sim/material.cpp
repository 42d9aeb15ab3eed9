#include "vigil/hw/sim/material.h"

#include <algorithm>
#include <cmath>

namespace vigil::sim {
namespace {

// Integer hash of a lattice point (a variant of the PCG/murmur finaliser).
std::uint32_t hash3(std::int64_t x, std::int64_t y, std::int64_t z, std::uint32_t seed) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull;
  h ^= static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  h ^= seed * 0x27D4EB2F165667C5ull;
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  return static_cast<std::uint32_t>(h);
}

double lattice(std::int64_t x, std::int64_t y, std::int64_t z, std::uint32_t seed) {
  return hash3(x, y, z, seed) / 4294967295.0;
}

double smooth(double t) { return t * t * (3.0 - 2.0 * t); }

double noiseOctave(const Eigen::Vector3d& p, std::uint32_t seed) {
  const double fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy),
             iz = static_cast<std::int64_t>(fz);
  const double tx = smooth(p.x() - fx), ty = smooth(p.y() - fy), tz = smooth(p.z() - fz);
  double v[2][2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) v[a][b][c] = lattice(ix + a, iy + b, iz + c, seed);
  auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
  const double x00 = lerp(v[0][0][0], v[1][0][0], tx), x10 = lerp(v[0][1][0], v[1][1][0], tx);
  const double x01 = lerp(v[0][0][1], v[1][0][1], tx), x11 = lerp(v[0][1][1], v[1][1][1], tx);
  return lerp(lerp(x00, x10, ty), lerp(x01, x11, ty), tz);
}

}  // namespace

double valueNoise(const Eigen::Vector3d& p, std::uint32_t seed, int octaves) {
  double sum = 0.0, weight = 0.0, amp = 1.0, freq = 1.0;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * noiseOctave(p * freq, seed + 7919u * o);
    weight += amp;
    amp *= 0.5;
    freq *= 2.0;
  }
  return sum / weight;
}

Eigen::Vector3d albedoAt(const Material& m, const Eigen::Vector3d& local) {
  double factor = 1.0;
  const Eigen::Vector3d q = local / std::max(m.scale, 1e-6);
  switch (m.texture) {
    case Texture::Uniform:
      break;
    case Texture::Noise:
      factor = 1.0 + m.amplitude * (2.0 * valueNoise(q, m.seed) - 1.0);
      break;
    case Texture::Stripes:
      factor = 1.0 + m.amplitude * std::sin(2.0 * M_PI * q.x()) +
               0.3 * m.amplitude * (2.0 * valueNoise(q * 3.0, m.seed) - 1.0);
      break;
    case Texture::Checker: {
      const auto parity = static_cast<std::int64_t>(std::floor(q.x()) + std::floor(q.y()) +
                                                    std::floor(q.z()));
      factor = 1.0 + ((parity & 1) ? m.amplitude : -m.amplitude);
      break;
    }
    case Texture::Plaid: {
      const double a = std::sin(2.0 * M_PI * q.x()) > 0.3 ? 1.0 : 0.0;
      const double b = std::sin(2.0 * M_PI * q.y()) > 0.3 ? 1.0 : 0.0;
      factor = 1.0 + m.amplitude * (0.6 * a + 0.6 * b - 0.6) +
               0.2 * m.amplitude * (2.0 * valueNoise(q * 4.0, m.seed) - 1.0);
      break;
    }
  }
  return (m.albedo * factor).cwiseMax(0.0).cwiseMin(1.0);
}

}  // namespace vigil::sim
