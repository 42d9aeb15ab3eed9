#include "translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace vigil::gui {

bool installTranslations(QCoreApplication& app, const QString& language) {
  if (language == QLatin1String("fr"))
    QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
  else
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
  if (language == QLatin1String("en")) return true;

  // Qt's own strings are optional (the qt6-translations package); Vigil's are embedded.
  auto* qt = new QTranslator(&app);
  if (qt->load(QStringLiteral("qtbase_") + language,
               QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QCoreApplication::installTranslator(qt);
  else
    delete qt;

  auto* vigil = new QTranslator(&app);
  if (!vigil->load(QStringLiteral(":/i18n/vigil_") + language)) {
    delete vigil;
    return false;
  }
  QCoreApplication::installTranslator(vigil);
  return true;
}

}  // namespace vigil::gui
