#pragma once
// The still picture the commissioning tabs work on: an 8-bit BGR copy of a live frame as
// the camera view shows it (the engine's image type).

#include <QImage>

#include <opencv2/core.hpp>

namespace vigil::gui {

cv::Mat bgrCopy(const QImage& frame);

}  // namespace vigil::gui
