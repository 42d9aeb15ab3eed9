#pragma once
// Private: UTC timestamps as ISO 8601 text ("2026-12-13T10:42:22.123Z"), which sort as text.
#include <string>

namespace vigil::incidents::detail {

std::string utcNow();
// Seconds since the epoch of "YYYY-MM-DDTHH:MM:SS[.mmm]Z" (or a date alone). Throws
// InputError naming the text.
double parseUtc(const std::string& text);
std::string formatUtc(double secondsSinceEpoch);

}  // namespace vigil::incidents::detail
