#include "vigil/core/light.h"

#include "vigil/core/error.h"

namespace vigil {

LightSource LightSource::distant(const Eigen::Vector3d& direction, double intensity) {
  checkInput(direction.allFinite() && direction.norm() > 1e-12,
             "a light direction must be a finite, non-zero vector");
  checkInput(intensity > 0.0, "a light's intensity must be positive");
  LightSource light;
  light.direction = direction.normalized();
  light.intensity = intensity;
  return light;
}

LightSource LightSource::near(const Eigen::Vector3d& position, const Eigen::Vector3d& aimPoint,
                              double intensity) {
  checkInput(position.allFinite() && aimPoint.allFinite(), "light position must be finite");
  const Eigen::Vector3d toLight = position - aimPoint;
  checkInput(toLight.norm() > 1e-6, "a near light cannot sit on its aim point");
  LightSource light = distant(toLight, intensity);
  light.position = position;
  return light;
}

}  // namespace vigil
