#pragma once
// Surface appearance of the simulated station: Lambertian albedo (BGR, 0..1) modulated by a
// deterministic procedural texture evaluated in the primitive's local frame.

#include <Eigen/Core>
#include <cstdint>

namespace vigil::sim {

enum class Texture {
  Uniform,   // plain albedo
  Noise,     // fractal value noise (concrete, ballast, board, walls)
  Stripes,   // bands across local x (wood, clothing)
  Checker,   // 3D checker (tiles)
  Plaid,     // crossed stripes (clothing)
};

struct Material {
  Eigen::Vector3d albedo{0.5, 0.5, 0.5};  // B, G, R in [0, 1]
  Texture texture = Texture::Uniform;
  double amplitude = 0.0;  // relative albedo modulation, 0..1
  double scale = 0.1;      // feature size, m
  std::uint32_t seed = 0;  // texture seed

  static Material plain(double b, double g, double r) {
    Material m;
    m.albedo = {b, g, r};
    return m;
  }
  Material& textured(Texture t, double amp, double featureSize) {
    texture = t, amplitude = amp, scale = featureSize;
    return *this;
  }
};

// The albedo at a point given in the primitive's local frame; every component stays in
// [0, 1].
Eigen::Vector3d albedoAt(const Material& material, const Eigen::Vector3d& local);

// Fractal value noise in [0, 1], deterministic in (p, seed).
double valueNoise(const Eigen::Vector3d& p, std::uint32_t seed, int octaves = 3);

}  // namespace vigil::sim
