#include "still_picture.h"

#include <opencv2/imgproc.hpp>

namespace vigil::gui {

cv::Mat bgrCopy(const QImage& frame) {
  const QImage rgb = frame.convertToFormat(QImage::Format_RGB888);
  const cv::Mat view(rgb.height(), rgb.width(), CV_8UC3, const_cast<uchar*>(rgb.constBits()),
                     static_cast<size_t>(rgb.bytesPerLine()));
  cv::Mat bgr;
  cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace vigil::gui
