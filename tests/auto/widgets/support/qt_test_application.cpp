#include "qt_test_application.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFont>
#include <QStyleFactory>
#include <QThread>

namespace vigil::test {

QApplication& ensureApplication() {
  if (auto* app = qobject_cast<QApplication*>(QCoreApplication::instance())) return *app;
  static int argc = 1;
  static char name[] = "vigil-test";
  static char* argv[] = {name, nullptr};
  // Deliberately never destroyed: widgets made by tests may outlive any scope we could
  // pick, and tearing Qt down at static destruction time gains nothing.
  auto* app = new QApplication(argc, argv);
  QApplication::setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
  QFont font(QStringLiteral("DejaVu Sans"));
  font.setPixelSize(12);
  QApplication::setFont(font);
  return *app;
}

void processEventsFor(int ms) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < ms) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(1);
  }
}

bool processEventsUntil(bool (*condition)(void*), void* context, int timeoutMs) {
  QElapsedTimer timer;
  timer.start();
  while (!condition(context)) {
    if (timer.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(1);
  }
  return true;
}

}  // namespace vigil::test
