#include "vigil/widgets/common/image_conversion.h"

#include "vigil/core/error.h"

#include <string>

namespace vigil::widgets {

QImage toQImage(const cv::Mat& image) {
  if (image.empty()) return {};
  const auto stride = static_cast<qsizetype>(image.step[0]);
  QImage::Format format = QImage::Format_Invalid;
  QImage::Format target = QImage::Format_Invalid;
  switch (image.type()) {
    case CV_8UC3:
      format = QImage::Format_BGR888;
      target = QImage::Format_RGB32;
      break;
    case CV_8UC4:
      // ARGB32 is 0xAARRGGBB in a native-endian 32-bit word: B, G, R, A bytes on little
      // endian, which is OpenCV's BGRA order.
      format = QImage::Format_ARGB32;
      target = QImage::Format_ARGB32;
      break;
    case CV_8UC1:
      format = QImage::Format_Grayscale8;
      target = QImage::Format_Grayscale8;
      break;
    default:
      throw InputError("cannot display an image of OpenCV type " + std::to_string(image.type()) +
                       " (depth " + std::to_string(image.depth()) + ", " +
                       std::to_string(image.channels()) +
                       " channels): expected 8-bit grey, BGR or BGRA");
  }
  // A view on the Mat's pixels; convertToFormat / copy makes the owning deep copy.
  const QImage view(image.data, image.cols, image.rows, stride, format);
  if (format == target) return view.copy();
  return view.convertToFormat(target);
}

}  // namespace vigil::widgets
