#pragma once
// Loads the interface language: Vigil's own catalogue (embedded as :/i18n/vigil_<lang>.qm by
// qt_add_translations) and Qt's (standard dialogs, the command-line help headings).

#include <QString>

class QCoreApplication;

namespace vigil::gui {

// `language` is "fr" or "en" (English is the source language: nothing to load). Sets the
// default QLocale so that numbers are written the language's way. Returns false when the
// catalogue for a non-English language is missing from the executable.
bool installTranslations(QCoreApplication& app, const QString& language);

}  // namespace vigil::gui
