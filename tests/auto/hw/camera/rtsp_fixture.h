#pragma once
// The real RTSP server of tests/support/rtsp_server.py as a child process of a test: started
// on a free port (or the same port again), killed abruptly (SIGKILL, as a crash or a cable
// pull) and always killed in the destructor, so a failing test never leaves it running. The
// child also dies with the test process (PR_SET_PDEATHSIG).
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace vigil::test {

class RtspFixture {
 public:
  // `frames`: a folder of PNG frames, served in name order
  RtspFixture(std::string frames, int fps) : frames_(std::move(frames)), fps_(fps) {}
  ~RtspFixture() { kill(); }
  RtspFixture(const RtspFixture&) = delete;
  RtspFixture& operator=(const RtspFixture&) = delete;

  const std::string& url() const { return url_; }

  void start() {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe failed");
    const std::string port = std::to_string(port_), fps = std::to_string(fps_);
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      dup2(out[1], 1);
      close(out[0]);
      close(out[1]);
      execl(VIGIL_PYTHON, VIGIL_PYTHON, VIGIL_RTSP_SERVER, "--frames", frames_.c_str(),
            "--port", port.c_str(), "--fps", fps.c_str(), "--path", "/cam", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    FILE* f = fdopen(out[0], "r");
    char line[256] = {0};
    const bool ok = f && fgets(line, sizeof line, f) && std::string(line).rfind("READY ", 0) == 0;
    if (f) fclose(f);
    if (!ok) {
      kill();
      throw std::runtime_error("the RTSP server did not start (packaging/install-deps.sh installs it)");
    }
    url_ = std::string(line + 6);
    url_.erase(url_.find_last_not_of("\r\n") + 1);
    port_ = std::stoi(url_.substr(url_.rfind(':') + 1));  // the same port on a restart
  }

  void kill() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  std::string frames_;
  int fps_;
  int port_ = 0;
  pid_t pid_ = -1;
  std::string url_;
};

}  // namespace vigil::test
