#include "window/display_name.h"

#include <QCoreApplication>
#include <QLatin1String>
#include <QRegularExpression>

#include "vigil/widgets/common/shown_text.h"

namespace vigil::gui {
namespace {

// The main window's translation context, where these names have always been translated.
constexpr const char* kContext = "vigil::gui::MainWindow";

const char* const kDisplayNames[] = {
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "simulated station"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "station"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "board"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "knife"),
    QT_TRANSLATE_NOOP("vigil::gui::MainWindow", "umbrella"),
};

}  // namespace

QString displayName(const QString& name) {
  for (const char* known : kDisplayNames)
    if (name == QLatin1String(known)) return QCoreApplication::translate(kContext, known);
  // The simulated station's other cameras (CaptureWorker::simulatedCameras).
  static const QRegularExpression platform(QStringLiteral("^simulated station \\(platform (\\d+)\\)$"));
  const QRegularExpressionMatch m = platform.match(name);
  if (m.hasMatch())
    return QCoreApplication::translate("vigil::gui::MainWindow", "simulated station (platform %1)")
        .arg(m.captured(1));
  // A name from a device or a station file: one harmless, bounded line (no bidi override,
  // controls visible), whatever a commissioning technician or a camera typed into it.
  return widgets::shownLine(name);
}

}  // namespace vigil::gui
