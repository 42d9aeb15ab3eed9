#pragma once
// Outside text (camera names, user names, notes, tags, audit details) for labels, cells,
// titles and tooltips: always plain text, its controls, bidi overrides and length made
// harmless by the engine's display rules (vigil/core/display_text.h).
#include <QString>
#include <string>

class QLabel;

namespace vigil::widgets {

// One line of a label, a cell or a title.
QString shownLine(const std::string& utf8, int maxChars = 200);
QString shownLine(const QString& text, int maxChars = 200);

// Several lines (notes): newlines and tabs kept, every other rule as shownLine.
QString shownText(const std::string& utf8, int maxChars = 20000);

// A tooltip showing `text` as it is. Qt decides by itself whether a tooltip is rich text
// (Qt::mightBeRichText), so the text is escaped inside an explicit rich-text paragraph that
// keeps its line breaks; each line goes through shownLine.
QString plainToolTip(const QString& text, int maxCharsPerLine = 200);

// A label that never interprets its text as markup (Qt::PlainText instead of AutoText).
QLabel* plainLabel(QLabel* label);

}  // namespace vigil::widgets
