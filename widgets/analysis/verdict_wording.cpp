#include "vigil/widgets/analysis/verdict_wording.h"

#include "vigil/widgets/analysis/distance_chart.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

namespace vigil::widgets {
namespace {

// The engine's functionality table (object_classifier.cpp), marked for translation. A test
// checks that every text the engine gives is here.
[[maybe_unused]] constexpr const char* kFunctionalityTexts[] = {
    QT_TRANSLATE_NOOP("vigil::Functionality", "a seat"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "someone sits on the bench"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "a bag is placed on the bench"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "someone is lying on the bench"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "someone stands up on the bench"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "a bag is abandoned on the bench"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "shelter from rain and wind while waiting"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "people wait inside the shelter"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "someone climbs on the shelter"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "a bag is abandoned in the shelter"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "someone stays in the shelter long after the trains have gone"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "a bin for litter"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "someone throws litter into the dustbin"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "a bag or parcel is left beside or inside the dustbin"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "someone searches the dustbin"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "a blade for cutting"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "a knife is held or shown on the platform"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "protection from rain"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "an umbrella is carried folded or held open in the rain"),
    QT_TRANSLATE_NOOP("vigil::Functionality", "an umbrella is brandished like a weapon"),
};

QString functionality(const std::string& english) {
  return QCoreApplication::translate("vigil::Functionality", english.c_str());
}

}  // namespace

QString verdictTitle(VerdictLabel label) {
  switch (label) {
    case VerdictLabel::Knife: return QCoreApplication::translate("vigil::widgets::VerdictWording", "KNIFE");
    case VerdictLabel::Umbrella: return QCoreApplication::translate("vigil::widgets::VerdictWording", "UMBRELLA");
    case VerdictLabel::Uncertain: break;
  }
  return QCoreApplication::translate("vigil::widgets::VerdictWording", "UNCERTAIN");
}

QString verdictReasonText(const VerdictAccount& v) {
  const QLocale locale;
  const QString shape = DistanceChart::displayName(QString::fromLatin1(toString(v.shape)));
  const QString distance = locale.toString(v.bestDistance, 'f', 3);
  const QString curvature = locale.toString(v.curvature, 'f', 2);
  const QString fits =
      QCoreApplication::translate("vigil::widgets::VerdictWording", "%1 fits best (d %2, curvature %3)")
          .arg(shape, distance, curvature);
  switch (v.reasonCode) {
    case VerdictReason::TooFewValid:
      return QCoreApplication::translate("vigil::widgets::VerdictWording", "only %1 % of the item's pixels are valid: item in shadow, saturated or too dark")
          .arg(locale.toString(100.0 * v.coveredFraction, 'f', 0));
    case VerdictReason::AlongBaseline:
      return QCoreApplication::translate("vigil::widgets::VerdictWording", "item axis lies along the light baseline (%1 degrees from vertical): curvature "
                                  "not observable with these two lights")
          .arg(locale.toString(std::abs(v.axisDeg), 'f', 0));
    case VerdictReason::NoTemplateFits:
      return QCoreApplication::translate("vigil::widgets::VerdictWording", "no template fits the item (nearest: %1, d %2, curvature %3): the item was not "
                                  "found inside the rectangle, or it is another shape")
          .arg(shape, distance, curvature);
    case VerdictReason::Faceted:
      return QCoreApplication::translate("vigil::widgets::VerdictWording", "%1: faceted, neither a flat blade nor a rounded canopy")
          .arg(fits);
    case VerdictReason::FlatOnlyTilted:
      return QCoreApplication::translate("vigil::widgets::VerdictWording",
                                         "the item looks flat only once tilted by %1 degrees (cuboid d %2, facing the "
                                         "camera %3): a tilted blade cannot be told from a curve the lights do not see")
          .arg(locale.toString(v.tiltDeg, 'f', 0), distance, locale.toString(v.untiltedCuboidDistance, 'f', 3));
    case VerdictReason::TooClose:
      return QCoreApplication::translate("vigil::widgets::VerdictWording", "%1, but the templates are too close to tell (confidence %2)")
          .arg(fits, locale.toString(v.confidence, 'f', 2));
    case VerdictReason::Decided:
      return v.shape == ShapeKind::Cuboid
                 ? QCoreApplication::translate("vigil::widgets::VerdictWording", "%1: flat like a blade").arg(fits)
                 : QCoreApplication::translate("vigil::widgets::VerdictWording", "%1: rounded like a folded umbrella")
                       .arg(fits);
  }
  return QString::fromStdString(v.reason);
}

QString objectClassName(ObjectClass c) {
  switch (c) {
    case ObjectClass::Bench: return QCoreApplication::translate("vigil::widgets::VerdictWording", "bench");
    case ObjectClass::Shelter: return QCoreApplication::translate("vigil::widgets::VerdictWording", "shelter");
    case ObjectClass::Dustbin: return QCoreApplication::translate("vigil::widgets::VerdictWording", "dustbin");
    case ObjectClass::Knife: return QCoreApplication::translate("vigil::widgets::VerdictWording", "knife");
    case ObjectClass::Umbrella: return QCoreApplication::translate("vigil::widgets::VerdictWording", "umbrella");
  }
  return QString();
}

QString objectFunctionText(ObjectClass c) { return functionality(functionalityOf(c).function); }

QStringList abnormalBehaviourTexts(ObjectClass c) {
  QStringList out;
  for (const std::string& text : functionalityOf(c).abnormal) out << functionality(text);
  return out;
}

QString objectLine(const VerdictAccount& v) {
  if (!v.objectClass) {
    if (v.reasonCode == VerdictReason::TooFewValid || v.reasonCode == VerdictReason::NoTemplateFits)
      return QCoreApplication::translate("vigil::widgets::VerdictWording",
                                         "Object: not classified (the item's shape was not measured)");
    return QString();
  }
  const QLocale locale;
  QString line = QCoreApplication::translate("vigil::widgets::VerdictWording", "Object: %1 (%2 %) · %3")
                     .arg(objectClassName(*v.objectClass), locale.toString(100.0 * v.objectConfidence, 'f', 0),
                          objectFunctionText(*v.objectClass));
  const QStringList abnormal = abnormalBehaviourTexts(*v.objectClass);
  if (!abnormal.isEmpty())
    line += QLatin1Char('\n') +
            QCoreApplication::translate("vigil::widgets::VerdictWording", "Alert if: %1").arg(abnormal.join(QStringLiteral("; ")));
  return line;
}

QString geometryLine(GeometrySource source) {
  switch (source) {
    case GeometrySource::Given: return QString();
    case GeometrySource::Floor:
      return QCoreApplication::translate("vigil::widgets::VerdictWording",
                                         "Distance from the floor under the holder's feet (calibrated camera)");
    case GeometrySource::LightsAim:
      return QCoreApplication::translate("vigil::widgets::VerdictWording",
                                         "Distance from the lights' aim set at commissioning (calibrated camera)");
    case GeometrySource::Depth:
      return QCoreApplication::translate("vigil::widgets::VerdictWording", "Distance from depth");
    case GeometrySource::Uncalibrated:
      return QCoreApplication::translate("vigil::widgets::VerdictWording",
                                         "Uncalibrated: distant lights assumed (commission this camera)");
  }
  return QString();
}

QString depthFallbackText(DepthFallback fallback) {
  switch (fallback) {
    case DepthFallback::None: return QString();
    case DepthFallback::NoFrame: return QCoreApplication::translate("vigil::widgets::VerdictWording",
                                                 "the depth sensor gave no frame (unplugged or stopped?)");
    case DepthFallback::BadFrame: return QCoreApplication::translate("vigil::widgets::VerdictWording",
                                                 "the depth frame is not a 16-bit depth image of the expected size");
    case DepthFallback::BadIntrinsics: return QCoreApplication::translate("vigil::widgets::VerdictWording",
                                                 "the depth sensor's intrinsics or pose are missing or absurd");
    case DepthFallback::NoValidDepth: return QCoreApplication::translate("vigil::widgets::VerdictWording",
                                                 "no valid depth on the region");
    case DepthFallback::NotCalibrated: return QCoreApplication::translate("vigil::widgets::VerdictWording",
                                                 "the camera is not calibrated, so the depth cannot be registered to it");
  }
  return QString();
}

QString geometryLine(const VerdictAccount& account) {
  if (account.geometry == GeometrySource::Depth && account.depthDistanceM > 0)
    return QCoreApplication::translate("vigil::widgets::VerdictWording", "Distance from depth: %1 m")
        .arg(QLocale().toString(account.depthDistanceM, 'f', 2));
  QString line = geometryLine(account.geometry);
  const QString why = depthFallbackText(account.depthFallback);
  if (!why.isEmpty()) {
    if (!line.isEmpty()) line += QLatin1Char('\n');
    line += QCoreApplication::translate("vigil::widgets::VerdictWording", "Depth not used: %1").arg(why);
  }
  return line;
}

}  // namespace vigil::widgets
