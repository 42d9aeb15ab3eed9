#pragma once
// A two-light shape bench that varies what a real rig varies (issue "items nobody tuned
// for"), rendered analytically: 640×480, orthographic, Lambertian, one object lying on a
// textured flat board or on a large torso-like cylinder (axis vertical), two distant lights in
// the x–z plane, ambient 20 %, noise σ = 2, cast shadows along the rows (the lights lie in the
// x–z plane, so a shadow falls along the image rows).
//
// Two recipes:
//  - Issue: the held-out set's recipe as the issue describes it: half-cylinder, prism (two 45°
//    facets) and cuboid with the axis within ±30° of vertical; a knife (flat blade 10–22 px
//    half-width) and a folded umbrella (a cylinder lying on the surface) with the axis in
//    ±90°; each light 30–60° from the view axis; uniform object albedo from one range for
//    every class; the operator's rectangle with a 10–25 % margin a side.
//  - Varied: lights 20–60° a side, narrow items (10–20 px half-width), prisms with facets of
//    35–55°, dark items (albedo from 0.12), low and high albedo contrast with the background,
//    rectangles with 5–35 % margin.
// Two halves (tune, held) draw from the same distributions with separate seed streams, so
// one can be tuned on and the other held back.
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vigil/core/light.h"

namespace vigil::sim {

enum class LabShape { HalfCylinder, Prism, Cuboid, Knife, Umbrella };
enum class LabRecipe { Issue, Varied };
enum class LabHalf { Tune, Held };

const char* toString(LabShape shape);  // half-cylinder, prism, cuboid, knife, umbrella
const char* toString(LabRecipe recipe);  // issue, varied
const char* toString(LabHalf half);      // tune, held
// Throw InputError naming the accepted values.
LabRecipe labRecipeFromString(const std::string& name);
LabHalf labHalfFromString(const std::string& name);

struct LabCase {
  int index = 0;
  LabShape shape = LabShape::Cuboid;
  bool torso = false;              // background: torso-like cylinder (else a flat board)
  double axisDeg = 0.0;            // image, counter-clockwise from the vertical
  double halfWidth = 20.0;         // px (radius of the cylinders)
  double length = 150.0;           // px along the axis
  double facetDeg = 45.0;          // prism facets' slope
  double cuboidHeight = 10.0;      // px
  cv::Point2d centre{320, 240};    // image px
  double lightLeftDeg = 40.0, lightRightDeg = 40.0;  // from the view axis
  double intensity = 0.75;
  double objectAlbedo = 0.6;       // grey level before the tint
  double backgroundAlbedo = 0.5;
  double textureAmplitude = 0.3;
  double torsoRadius = 320.0;      // px
  double torsoCentreX = 320.0;     // image column of the torso's axis
  double marginLo = 0.10, marginHi = 0.25;
  double ambient = 0.2, noiseSigma = 2.0;
  std::uint32_t seed = 1;          // texture, tint, noise and rectangle draws
  int width = 640, height = 480;

  double steeperLightDeg() const { return std::max(lightLeftDeg, lightRightDeg); }
  // "knife"/"umbrella" for threats, else the shape's name.
  std::string label() const { return toString(shape); }
};

// `count` cases of each of the five classes, interleaved, from seed, recipe and half. Case i
// depends only on (seed, recipe, half, i).
std::vector<LabCase> makeLabCases(std::uint32_t seed, int count, LabRecipe recipe, LabHalf half);

struct LabRender {
  cv::Mat ambient;               // CV_8UC3, lights off
  std::vector<cv::Mat> lit;      // CV_8UC3, light k on (plus ambient)
  std::vector<LightSource> lights;  // as given to the solver: distant, left then right
  cv::Mat normals;               // CV_32FC3 (x, y, z) true normals, Vigil frame
  cv::Mat objectMask;            // CV_8U 255 on the object
  cv::Rect box;                  // tight box of the object
  cv::Rect roi;                  // the operator's loose rectangle
};

LabRender renderLabCase(const LabCase& c);

}  // namespace vigil::sim
