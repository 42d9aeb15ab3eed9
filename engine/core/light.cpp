#include "vigil/core/light.h"

#include "vigil/core/error.h"

namespace vigil {

LightSource LightSource::distant(const Eigen::Vector3d& direction, double intensity) {
  // The norm of a vector with components near 1e200 overflows (fuzzing found it: the
  // direction came out (0, 0, 0)), so it is taken on the vector scaled to its largest
  // component.
  const double largest = direction.allFinite() ? direction.cwiseAbs().maxCoeff() : 0.0;
  checkInput(direction.allFinite() && largest > 0.0 && direction.norm() > 1e-12,
             "a light direction must be a finite, non-zero vector");
  checkInput(intensity > 0.0, "a light's intensity must be positive");
  LightSource light;
  light.direction = (direction / largest).normalized();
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
