#pragma once
// One look for the workstation's charts: the widget palette's colours on a transparent
// background (the dark theme shows through), small margins, readable axis labels.

#include <QChart>
#include <QPalette>

namespace vigil::widgets {

void styleChart(QChart* chart, const QPalette& palette);
// Colours the chart's current axes (call after adding them).
void styleAxes(QChart* chart, const QPalette& palette);

}  // namespace vigil::widgets
