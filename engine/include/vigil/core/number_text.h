#pragma once
// Numbers in the engine's own English texts (verdict reasons, calibration checks): fixed
// notation with `digits` decimals, written by the C++ stream (the program's global locale,
// classic unless someone changes it).
#include <sstream>
#include <string>

namespace vigil {

inline std::string fixedText(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace vigil
