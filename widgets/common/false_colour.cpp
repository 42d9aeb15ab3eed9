#include "vigil/widgets/common/false_colour.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace vigil::widgets {
namespace {

struct Stop {
  double t;
  int r, g, b;
};

QColor interpolate(const Stop* stops, int count, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  for (int k = 1; k < count; ++k) {
    if (t <= stops[k].t) {
      const Stop& a = stops[k - 1];
      const Stop& b = stops[k];
      const double u = (t - a.t) / (b.t - a.t);
      return QColor(qRound(a.r + u * (b.r - a.r)), qRound(a.g + u * (b.g - a.g)),
                    qRound(a.b + u * (b.b - a.b)));
    }
  }
  const Stop& last = stops[count - 1];
  return QColor(last.r, last.g, last.b);
}

constexpr Stop kDiverging[] = {
    {0.0, 0x21, 0x66, 0xac}, {0.25, 0x67, 0xa9, 0xcf}, {0.5, 0xf7, 0xf7, 0xf7},
    {0.75, 0xef, 0x8a, 0x62}, {1.0, 0xb2, 0x18, 0x2b}};
constexpr Stop kSequential[] = {
    {0.0, 0x44, 0x01, 0x54}, {0.25, 0x3b, 0x52, 0x8b}, {0.5, 0x21, 0x91, 0x8c},
    {0.75, 0x5e, 0xc9, 0x62}, {1.0, 0xfd, 0xe7, 0x25}};
constexpr Stop kGrey[] = {{0.0, 0, 0, 0}, {1.0, 255, 255, 255}};

std::array<QRgb, 256> table(ColourScale scale) {
  std::array<QRgb, 256> lut{};
  for (int k = 0; k < 256; ++k) lut[k] = scaleColour(scale, k / 255.0).rgb();
  return lut;
}

}  // namespace

QColor scaleColour(ColourScale scale, double t) {
  switch (scale) {
    case ColourScale::Diverging: return interpolate(kDiverging, 5, t);
    case ColourScale::Sequential: return interpolate(kSequential, 5, t);
    case ColourScale::Grey: return interpolate(kGrey, 2, t);
  }
  return {};
}

QImage falseColour(const cv::Mat& values, const cv::Mat& mask, ColourScale scale, double low,
                   double high) {
  if (values.empty() || values.type() != CV_32F) return {};
  if (!mask.empty() && (mask.type() != CV_8U || mask.size() != values.size())) return {};
  const std::array<QRgb, 256> lut = table(scale);
  const double span = high > low ? high - low : 1.0;
  const QRgb invalid = kInvalidColour.rgb();
  QImage image(values.cols, values.rows, QImage::Format_RGB32);
  for (int y = 0; y < values.rows; ++y) {
    const float* v = values.ptr<float>(y);
    const uchar* m = mask.empty() ? nullptr : mask.ptr<uchar>(y);
    auto* out = reinterpret_cast<QRgb*>(image.scanLine(y));
    for (int x = 0; x < values.cols; ++x) {
      if ((m && !m[x]) || !std::isfinite(v[x])) {
        out[x] = invalid;
        continue;
      }
      const double t = std::clamp((v[x] - low) / span, 0.0, 1.0);
      out[x] = lut[static_cast<int>(std::lround(t * 255.0))];
    }
  }
  return image;
}

QImage legendBar(ColourScale scale, int width, int height) {
  if (width <= 0 || height <= 0) return {};
  QImage image(width, height, QImage::Format_RGB32);
  for (int x = 0; x < width; ++x) {
    const QRgb c = scaleColour(scale, width == 1 ? 0.5 : double(x) / (width - 1)).rgb();
    for (int y = 0; y < height; ++y) image.setPixel(x, y, c);
  }
  return image;
}

}  // namespace vigil::widgets
