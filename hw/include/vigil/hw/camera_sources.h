#pragma once
// Real cameras: OpenCV capture (USB index, video file, RTSP/HTTP URL) with reconnection
// and back-off, and image folders.

#include <memory>
#include <string>
#include <vector>

#include "vigil/hw/frame_source.h"

namespace vigil::hw {

struct OpenCvSourceOptions {
  std::string spec;  // "0" (USB index), a video file, or rtsp://, http(s):// URL
  std::chrono::milliseconds openTimeout{5000};
  int maxReconnects = 5;  // streams only; a file that ends is an error, not a reconnect
  // Video files: deliver one frame per 1/fps of the file, as a camera would, instead of as
  // fast as they decode.
  bool realTime = false;
};

// Opens the source; throws DeviceError naming it when it cannot be opened (no such camera
// index, unreadable file, URL that never answers within openTimeout).
std::unique_ptr<FrameSource> openOpenCvSource(const OpenCvSourceOptions& options);

// Images of a folder in name order (png, jpg, jpeg, bmp, tif, tiff), at `fps`, optionally
// looping. Throws InputError when the folder holds no image.
std::unique_ptr<FrameSource> openFolderSource(const std::string& folder, double fps = 15.0,
                                              bool loop = false);

}  // namespace vigil::hw
