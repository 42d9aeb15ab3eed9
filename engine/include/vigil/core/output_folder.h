#pragma once
// Writes a command's result files all-or-nothing: files go to a hidden staging folder next
// to the destination and are moved in by commit(). If commit() is never reached (an error,
// an exception), the destructor removes the staging folder and, if this object created it,
// the destination folder too. Nothing half-written is ever left behind.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace vigil {

class OutputFolder {
 public:
  // Creates the staging folder. Throws OutputError when the destination's parent cannot be
  // written or the destination exists and is not a folder.
  explicit OutputFolder(const std::string& destination);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Writes an image (format from the extension: .png, .tiff; TIFFs uncompressed, exact for
  // float data). Throws OutputError.
  void writeImage(const std::string& name, const cv::Mat& image);
  void writeText(const std::string& name, const std::string& text);

  // Moves every staged file into the destination (replacing files of the same name).
  void commit();

  const std::string& destination() const { return destination_; }

 private:
  std::string destination_;
  std::string staging_;
  std::vector<std::string> files_;
  bool createdDestination_ = false;
  bool committed_ = false;
};

}  // namespace vigil
