#include "utc_time.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "vigil/core/error.h"

namespace vigil::incidents::detail {

std::string formatUtc(double seconds) {
  const double whole = std::floor(seconds);
  const auto t = static_cast<std::time_t>(whole);
  int ms = static_cast<int>(std::lround((seconds - whole) * 1000.0));
  std::time_t tt = t;
  if (ms >= 1000) {
    ms -= 1000;
    ++tt;
  }
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buffer;
}

std::string utcNow() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return formatUtc(std::chrono::duration<double>(now).count());
}

double parseUtc(const std::string& text) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, s = 0, ms = 0;
  char tail[8] = {0};
  const int n = std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d.%3d%1s", &y, &mo, &d, &h, &mi, &s,
                            &ms, tail);
  const bool dateOnly = n == 3 && text.size() == 10;
  if (!dateOnly && n < 6)
    throw InputError("\"" + text + "\" is not a UTC time like 2026-12-13 or 2026-12-13T10:42:22Z");
  if (mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || s > 60)
    throw InputError("\"" + text + "\" is not a valid UTC date and time");
  std::tm tm{};
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = s;
  return static_cast<double>(timegm(&tm)) + (n >= 7 ? ms / 1000.0 : 0.0);
}

}  // namespace vigil::incidents::detail
