#include "vigil/core/error.h"

namespace vigil {

void checkInput(bool condition, const std::string& message) {
  if (!condition) throw InputError(message);
}

std::string sizeToString(int width, int height) {
  return std::to_string(width) + "\u00d7" + std::to_string(height);
}

}  // namespace vigil
