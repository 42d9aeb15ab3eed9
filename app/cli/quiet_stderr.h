#pragma once
// Image decoders (libpng, libjpeg) print their own complaints on stderr, but the contract
// is one line: QuietStderr silences fd 2 for its lifetime, in single-threaded commands.
#include <fcntl.h>
#include <unistd.h>

namespace vigil::cli {

class QuietStderr {
 public:
  QuietStderr() : saved_(::dup(2)) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, 2), ::close(null);
  }
  ~QuietStderr() {
    if (saved_ >= 0) ::dup2(saved_, 2), ::close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
};

}  // namespace vigil::cli
