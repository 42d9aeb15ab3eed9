#include "vigil/core/progress.h"

namespace vigil {

void Progress::checkCancelled() const {
  if (cancelled()) throw Cancelled();
}

Progress& Progress::none() {
  static Progress silent;
  return silent;
}

}  // namespace vigil
