#pragma once
// The inputs `normals` and `classify` share (DESIGN.md: classify takes the same inputs as
// normals): --image/--light pairs, --ambient, and the near-light geometry.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "vigil/photometric/photometric_files.h"
#include "vigil/photometric/photometric_stereo.h"

namespace vigil::cli {

struct PhotometricInputs {
  std::vector<std::string> images, lights;
  std::string ambient;
  double distance = 2.0, focal = 0.0;

  void define(CLI::App& app) {
    app.add_option("--image", images, "Image under light k (repeat, in light order)")->required();
    app.add_option("--light", lights,
                   "Light k: direction x,y,z (surface to light) or near position pos:x,y,z (m); "
                   "camera frame x right, y up, z towards the camera; an optional fourth number "
                   "is its relative intensity (default 1)")
        ->required();
    app.add_option("--ambient", ambient, "Frame with every light off (subtracted)");
    app.add_option("--distance", distance, "Near lights: target distance in m (default 2)");
    app.add_option("--focal", focal, "Near lights: focal length in pixels (default: width)");
  }

  // Solver options with the near-light geometry filled in (not yet checked).
  PhotometricOptions options() const {
    PhotometricOptions o = PhotometricOptions::policy();
    o.nearDistance = distance;
    o.focalPx = focal;
    return o;
  }

  // Reads and checks the images and lights. Throws InputError.
  PhotometricSet load() const { return loadPhotometricSet(images, lights, ambient, distance); }
};

}  // namespace vigil::cli
