#include "vigil/photometric/photometric_files.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "vigil/core/error.h"
#include "vigil/photometric/photometric_stereo.h"

namespace vigil {

LightSource parseLightSpec(const std::string& spec, const Eigen::Vector3d& aimPoint) {
  std::string body = spec;
  const bool nearLight = body.rfind("pos:", 0) == 0;
  if (nearLight) body = body.substr(4);
  std::vector<double> v;
  std::stringstream in(body);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      checkInput(used == item.size(), "");
    } catch (const std::exception&) {
      throw InputError("light \"" + spec + "\" is not x,y,z or pos:x,y,z (three numbers)");
    }
  }
  checkInput((v.size() == 3 || v.size() == 4) && std::isfinite(v[0]) && std::isfinite(v[1]) &&
                 std::isfinite(v[2]),
             "light \"" + spec + "\" is not x,y,z or pos:x,y,z (three finite numbers)");
  // An optional fourth number: the light's relative intensity (a dataset's light table).
  const double intensity = v.size() == 4 ? v[3] : 1.0;
  checkInput(std::isfinite(intensity) && intensity > 0.0,
             "light \"" + spec + "\" has a non-positive intensity (the fourth number)");
  const Eigen::Vector3d p(v[0], v[1], v[2]);
  if (nearLight) {
    checkInput((p - aimPoint).norm() > 1e-6,
               "near light \"" + spec + "\" sits on the target it should light");
    return LightSource::near(p, aimPoint, intensity);
  }
  checkInput(p.norm() > 1e-12, "light \"" + spec + "\" is a zero vector: give its direction");
  return LightSource::distant(p, intensity);
}

namespace {

std::uint32_t crc32(const unsigned char* data, size_t n, std::uint32_t crc = 0xFFFFFFFFu) {
  for (size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc;
}

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

// A PNG whose chunk structure or checksums are broken. Checked before decoding because libpng
// reports such files on stderr by itself, which would break the CLI's one-line errors.
bool brokenPng(const std::vector<unsigned char>& b) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 8 || !std::equal(sig, sig + 8, b.begin())) return false;  // not a PNG
  size_t at = 8;
  while (at + 12 <= b.size()) {
    const std::uint32_t len = be32(&b[at]);
    if (len > b.size() - at - 12) return true;
    const std::uint32_t crc = crc32(&b[at + 4], len + 4) ^ 0xFFFFFFFFu;
    if (crc != be32(&b[at + 8 + len])) return true;
    if (std::equal(&b[at + 4], &b[at + 8], "IEND")) return false;
    at += 12 + len;
  }
  return true;  // no IEND
}

}  // namespace

cv::Mat readImageFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  checkInput(std::filesystem::is_regular_file(path, ec),
             what + " \"" + path + "\" does not exist or is not a file");
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  checkInput(in.good() || in.eof(), what + " \"" + path + "\" cannot be read");
  checkInput(!brokenPng(bytes), what + " \"" + path + "\" cannot be read as an image (corrupt PNG)");
  cv::Mat image;
  try {
    if (!bytes.empty()) image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    image.release();
  }
  checkInput(!image.empty(), what + " \"" + path + "\" cannot be read as an image (corrupt or "
                                                   "unsupported format)");
  checkInput(image.depth() == CV_8U || image.depth() == CV_16U,
             what + " \"" + path + "\" must be 8-bit or 16-bit");
  return image;
}

PhotometricSet loadPhotometricSet(const std::vector<std::string>& imagePaths,
                                  const std::vector<std::string>& lightSpecs,
                                  const std::string& ambientPath, double nearDistance) {
  checkInput(imagePaths.size() >= 2,
             "photometric stereo needs at least 2 images (--image), got " +
                 std::to_string(imagePaths.size()));
  checkInput(lightSpecs.size() == imagePaths.size(),
             std::to_string(imagePaths.size()) + " images but " +
                 std::to_string(lightSpecs.size()) + " lights: give one --light per --image");
  PhotometricSet set;
  for (const std::string& spec : lightSpecs)
    set.lights.push_back(parseLightSpec(spec, Eigen::Vector3d(0.0, 0.0, -nearDistance)));
  for (size_t k = 0; k < imagePaths.size(); ++k)
    set.images.push_back(readImageFile(imagePaths[k], "light " + std::to_string(k + 1) + " image"));
  if (!ambientPath.empty()) set.ambient = readImageFile(ambientPath, "ambient image");
  checkSameSize(set.images, set.ambient);
  return set;
}

}  // namespace vigil
