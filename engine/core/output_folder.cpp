#include "vigil/core/output_folder.h"

#include <opencv2/imgcodecs.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <system_error>

#include "vigil/core/error.h"

namespace fs = std::filesystem;

namespace vigil {
namespace {

std::string reason(const std::error_code& ec) { return ec.message(); }

std::string randomSuffix() {
  std::random_device rd;
  return std::to_string(rd() % 1000000000u);
}

}  // namespace

OutputFolder::OutputFolder(const std::string& destination) : destination_(destination) {
  if (destination.empty()) throw OutputError("no output folder given");
  std::error_code ec;
  const fs::path dest(destination);
  if (fs::exists(dest, ec) && !fs::is_directory(dest, ec))
    throw OutputError("cannot write to " + destination + ": it exists and is not a folder");
  if (!fs::exists(dest, ec)) {
    if (!fs::create_directories(dest, ec) || ec)
      throw OutputError("cannot create output folder " + destination + ": " +
                        (ec ? reason(ec) : std::string("unknown error")));
    createdDestination_ = true;
  }
  const fs::path staging = dest / (".vigil-staging-" + randomSuffix());
  if (!fs::create_directory(staging, ec) || ec) {
    const std::string why = ec ? reason(ec) : std::string("unknown error");
    if (createdDestination_) fs::remove_all(dest, ec);
    throw OutputError("cannot write to " + destination + ": " + why);
  }
  staging_ = staging.string();
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  if (!committed_ && createdDestination_) fs::remove_all(destination_, ec);
}

void OutputFolder::writeImage(const std::string& name, const cv::Mat& image) {
  const std::string path = (fs::path(staging_) / name).string();
  // OpenCV compresses 3-channel float TIFFs as SGILOG (lossy LogLuv colour): store them
  // uncompressed so that normals and albedo read back bit for bit.
  std::vector<int> params;
  const std::string ext = fs::path(name).extension().string();
  if (ext == ".tiff" || ext == ".tif") params = {cv::IMWRITE_TIFF_COMPRESSION, 1};
  bool ok = false;
  try {
    ok = cv::imwrite(path, image, params);
  } catch (const cv::Exception& e) {
    throw OutputError("cannot write " + name + ": " + e.what());
  }
  if (!ok) throw OutputError("cannot write " + name + " in " + destination_);
  files_.push_back(name);
}

void OutputFolder::writeText(const std::string& name, const std::string& text) {
  const std::string path = (fs::path(staging_) / name).string();
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.flush();
  if (!out) throw OutputError("cannot write " + name + " in " + destination_ + ": " +
                              std::strerror(errno));
  files_.push_back(name);
}

void OutputFolder::commit() {
  std::error_code ec;
  for (const std::string& name : files_) {
    fs::rename(fs::path(staging_) / name, fs::path(destination_) / name, ec);
    if (ec) throw OutputError("cannot move " + name + " into " + destination_ + ": " + reason(ec));
  }
  fs::remove_all(staging_, ec);
  staging_.clear();
  committed_ = true;
}

}  // namespace vigil
