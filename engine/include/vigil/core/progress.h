#pragma once
// Progress and cancellation for long engine work, without Qt (like CloudCompare's
// GenericProgressCallback). Engine code always receives a Progress&; passing
// Progress::none() means nobody listens, so the engine never branches on a null pointer.

#include <atomic>
#include <string>

namespace vigil {

class Progress {
 public:
  virtual ~Progress() = default;

  // fraction in [0, 1]; step names the current stage for a person ("rendering light 2").
  virtual void report(double fraction, const std::string& step) { (void)fraction, (void)step; }

  // True once the user asked to stop; long loops check it and throw Cancelled.
  virtual bool cancelled() const { return false; }

  // Throws Cancelled when cancelled() is true.
  void checkCancelled() const;

  // A shared listener that ignores everything and never cancels.
  static Progress& none();
};

// Thrown by engine work that stopped because its Progress was cancelled.
class Cancelled : public std::exception {
 public:
  const char* what() const noexcept override { return "cancelled by the user"; }
};

// A Progress whose cancel flag can be set from another thread.
class CancellableProgress : public Progress {
 public:
  void cancel() { cancelled_.store(true); }
  bool cancelled() const override { return cancelled_.load(); }

 private:
  std::atomic<bool> cancelled_{false};
};

}  // namespace vigil
