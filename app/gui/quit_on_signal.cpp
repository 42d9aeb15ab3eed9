#include "quit_on_signal.h"

#include <QApplication>
#include <QSocketNotifier>

#include <csignal>
#include <sys/socket.h>
#include <unistd.h>

namespace vigil::gui {
namespace {

int g_socketPair[2] = {-1, -1};

void onSignal(int /*signal*/) {
  const char byte = 1;
  [[maybe_unused]] const ssize_t written = ::write(g_socketPair[0], &byte, 1);
}

}  // namespace

bool quitOnTerminationSignals(QObject* parent) {
  if (g_socketPair[0] >= 0) return true;
  if (::socketpair(AF_UNIX, SOCK_STREAM, 0, g_socketPair) != 0) return false;
  auto* notifier = new QSocketNotifier(g_socketPair[1], QSocketNotifier::Read, parent);
  QObject::connect(notifier, &QSocketNotifier::activated, parent, [notifier] {
    notifier->setEnabled(false);
    char byte = 0;
    [[maybe_unused]] const ssize_t got = ::read(g_socketPair[1], &byte, 1);
    // Closing the windows first lets them save their settings, as on File > Quit.
    QApplication::closeAllWindows();
    QCoreApplication::quit();
  });
  struct sigaction action = {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &action, nullptr);
  return true;
}

}  // namespace vigil::gui
