#pragma once
// A light of the photometric rig, in Vigil's camera frame: x right (image columns), y up,
// z towards the camera; metres.

#include <Eigen/Core>
#include <optional>

namespace vigil {

struct LightSource {
  // Unit vector from the surface towards the light. For a near light, the direction at the
  // aim point (the target the light is pointed at).
  Eigen::Vector3d direction{0.0, 0.0, 1.0};
  // Set for a near point light: its position in the camera frame (m). Unset: distant light.
  std::optional<Eigen::Vector3d> position;
  // Irradiance on a surface facing the light (distant), or at the aim point (near), in
  // units of the sensor's full scale for albedo 1.
  double intensity = 0.75;

  bool isNear() const { return position.has_value(); }

  // A distant light along direction (normalised). Throws InputError on a zero or non-finite
  // vector.
  static LightSource distant(const Eigen::Vector3d& direction, double intensity = 0.75);
  // A near light at position, aimed at aimPoint (both camera frame, m).
  static LightSource near(const Eigen::Vector3d& position, const Eigen::Vector3d& aimPoint,
                          double intensity = 0.75);
};

}  // namespace vigil
