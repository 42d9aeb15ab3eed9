#include "evidence_images.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <exception>

namespace vigil::report {

namespace {

bool isFrameName(const std::string& name) {
  return name == "ambient" || name.rfind("light", 0) == 0;
}

const incidents::EvidenceBlob* blobNamed(const incidents::Incident& incident, const std::string& name) {
  for (const incidents::EvidenceBlob& b : incident.evidence)
    if (b.name == name) return &b;
  return nullptr;
}

// Decodes one blob; a blob that does not decode (or has no bytes) gives an empty Mat and a
// line in `problems`.
cv::Mat decoded(const incidents::EvidenceBlob& blob, QStringList* problems) {
  if (blob.data.empty()) {
    if (problems) *problems << QStringLiteral("%1: no data read").arg(QString::fromStdString(blob.name));
    return {};
  }
  try {
    return blob.decode();
  } catch (const std::exception& e) {
    if (problems) *problems << QStringLiteral("%1: %2").arg(QString::fromStdString(blob.name), QString::fromUtf8(e.what()));
    return {};
  }
}

QRgb lerp(QRgb a, QRgb b, double t) {
  auto mix = [t](int x, int y) { return static_cast<int>(x + (y - x) * t + 0.5); };
  return qRgb(mix(qRed(a), qRed(b)), mix(qGreen(a), qGreen(b)), mix(qBlue(a), qBlue(b)));
}

QRgb rampColour(Ramp ramp, double t) {
  t = std::clamp(t, 0.0, 1.0);
  switch (ramp) {
    case Ramp::Diverging:
      return t < 0.5 ? lerp(qRgb(0x3b, 0x4c, 0xc0), qRgb(0xf7, 0xf7, 0xf7), t * 2)
                     : lerp(qRgb(0xf7, 0xf7, 0xf7), qRgb(0xb4, 0x04, 0x26), (t - 0.5) * 2);
    case Ramp::Sequential:
      return t < 0.5 ? lerp(qRgb(0x44, 0x01, 0x54), qRgb(0x21, 0x91, 0x8c), t * 2)
                     : lerp(qRgb(0x21, 0x91, 0x8c), qRgb(0xfd, 0xe7, 0x25), (t - 0.5) * 2);
    case Ramp::Grey: {
      const int v = static_cast<int>(t * 255 + 0.5);
      return qRgb(v, v, v);
    }
  }
  return 0;
}

}  // namespace

QImage toImage(const cv::Mat& image) {
  if (image.empty()) return {};
  cv::Mat eight;
  if (image.depth() == CV_8U) {
    eight = image;
  } else if (image.depth() == CV_16U) {
    double high = 0;
    cv::minMaxLoc(image.reshape(1), nullptr, &high);
    image.convertTo(eight, CV_8U, high > 0 ? 255.0 / high : 1.0);
  } else {
    return {};
  }
  cv::Mat bgra;
  switch (eight.channels()) {
    case 1: cv::cvtColor(eight, bgra, cv::COLOR_GRAY2BGRA); break;
    case 3: cv::cvtColor(eight, bgra, cv::COLOR_BGR2BGRA); break;
    case 4: bgra = eight; break;
    default: return {};
  }
  QImage out(bgra.cols, bgra.rows, QImage::Format_RGB32);
  for (int y = 0; y < bgra.rows; ++y)
    std::copy_n(bgra.ptr<uchar>(y), bgra.cols * 4, out.scanLine(y));
  return out;
}

QVector<QPair<QString, QImage>> frameImages(const incidents::Incident& incident, QStringList* problems) {
  QVector<QPair<QString, QImage>> frames;
  for (const incidents::EvidenceBlob& b : incident.evidence) {
    if (!isFrameName(b.name)) continue;
    const QImage image = toImage(decoded(b, problems));
    if (!image.isNull()) frames.append({QString::fromStdString(b.name), image});
  }
  return frames;
}

NormalMap normalMapOf(const incidents::Incident& incident, QStringList* problems) {
  NormalMap map;
  auto read = [&](const char* name, int type) -> cv::Mat {
    const incidents::EvidenceBlob* b = blobNamed(incident, name);
    if (!b) return {};
    cv::Mat m = decoded(*b, problems);
    if (!m.empty() && m.type() != type) {
      if (problems) *problems << QStringLiteral("%1: unexpected pixel type").arg(QLatin1String(name));
      return {};
    }
    return m;
  };
  map.mask = read("mask", CV_8U);
  if (map.mask.empty()) return {};
  map.nx = read("nx", CV_32F);
  map.ny = read("ny", CV_32F);
  map.nz = read("nz", CV_32F);
  map.albedo = read("albedo", CV_32F);
  for (cv::Mat* m : {&map.nx, &map.ny, &map.nz, &map.albedo})
    if (!m->empty() && m->size() != map.mask.size()) {
      if (problems) *problems << QStringLiteral("normal maps of different sizes");
      return {};
    }
  return map;
}

QMap<QString, double> distancesOf(const incidents::Incident& incident) {
  QMap<QString, double> out;
  const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(incident.distancesJson)).object();
  for (auto it = o.begin(); it != o.end(); ++it)
    if (it.value().isDouble()) out.insert(it.key(), it.value().toDouble());
  return out;
}

QImage mapImage(const cv::Mat& values, const cv::Mat& mask, Ramp ramp, double low, double high) {
  if (values.empty() || values.type() != CV_32F) return {};
  if (!mask.empty() && (mask.size() != values.size() || mask.type() != CV_8U)) return {};
  const double span = high > low ? high - low : 1.0;
  QImage out(values.cols, values.rows, QImage::Format_RGB32);
  const QRgb invalid = qRgb(0x30, 0x30, 0x34);
  for (int y = 0; y < values.rows; ++y) {
    auto* line = reinterpret_cast<QRgb*>(out.scanLine(y));
    const float* v = values.ptr<float>(y);
    const uchar* m = mask.empty() ? nullptr : mask.ptr<uchar>(y);
    for (int x = 0; x < values.cols; ++x)
      line[x] = (m && !m[x]) ? invalid : rampColour(ramp, (v[x] - low) / span);
  }
  return out;
}

}  // namespace vigil::report
