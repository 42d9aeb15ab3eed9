#include "vigil/core/version.h"

namespace vigil {

const char* versionString() { return VIGIL_VERSION_STRING; }

}  // namespace vigil
