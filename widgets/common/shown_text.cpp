#include "vigil/widgets/common/shown_text.h"

#include <QLabel>
#include <QStringList>
#include <algorithm>

#include "vigil/core/display_text.h"

namespace vigil::widgets {

QString shownLine(const std::string& utf8, int maxChars) {
  return QString::fromStdString(displayLine(utf8, static_cast<std::size_t>(std::max(1, maxChars))));
}

QString shownLine(const QString& text, int maxChars) { return shownLine(text.toStdString(), maxChars); }

QString shownText(const std::string& utf8, int maxChars) {
  return QString::fromStdString(displayText(utf8, static_cast<std::size_t>(std::max(1, maxChars))));
}

QString plainToolTip(const QString& text, int maxCharsPerLine) {
  QStringList lines;
  for (const QString& line : text.split(u'\n')) lines << shownLine(line, maxCharsPerLine).toHtmlEscaped();
  return QStringLiteral("<p style='white-space:pre'>") + lines.join(QStringLiteral("<br>")) + QStringLiteral("</p>");
}

QLabel* plainLabel(QLabel* label) {
  label->setTextFormat(Qt::PlainText);
  return label;
}

}  // namespace vigil::widgets
