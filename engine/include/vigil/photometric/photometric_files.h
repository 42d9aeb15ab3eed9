#pragma once
// Inputs of photometric stereo as a person gives them: image files and light specs
// ("x,y,z" for a distant light's direction, "pos:x,y,z" for a near light's position in
// metres, Vigil camera frame: x right, y up, z towards the camera).

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vigil/core/light.h"

namespace vigil {

// Parses a light spec: x,y,z (distant direction) or pos:x,y,z (near position), each with an
// optional fourth number, the light's relative intensity (default 1). A near light is aimed at aimPoint. Throws InputError naming the spec
// on a syntax error, a non-finite value or a zero direction.
LightSource parseLightSpec(const std::string& spec,
                           const Eigen::Vector3d& aimPoint = Eigen::Vector3d(0.0, 0.0, -2.0));

// Reads an image file unchanged (8/16-bit, grey or colour). Throws InputError when it does
// not exist or cannot be decoded ("what" names it in the message: "light 2 image").
cv::Mat readImageFile(const std::string& path, const std::string& what);

struct PhotometricSet {
  std::vector<cv::Mat> images;
  std::vector<LightSource> lights;
  cv::Mat ambient;  // empty when not given
};

// Loads and checks a set: as many lights as images (at least 2), every file readable, all of
// one size. Throws InputError with a message naming the problem.
PhotometricSet loadPhotometricSet(const std::vector<std::string>& imagePaths,
                                  const std::vector<std::string>& lightSpecs,
                                  const std::string& ambientPath, double nearDistance);

}  // namespace vigil
