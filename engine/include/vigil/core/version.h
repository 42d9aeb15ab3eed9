#pragma once

namespace vigil {

// The project version, "MAJOR.MINOR.PATCH".
const char* versionString();

}  // namespace vigil
