#pragma once
// Ground-truth VPs in the CSV format of the Eurasian Cities Dataset as the project stores
// it (data/README.md): one row per VP,
//   image,width,height,focal_px,pp_x,pp_y,split,vp_id,kind,vp_x,vp_y,vp_hx,vp_hy,vp_hw,...,
//   hor_y0,hor_yW
// Required columns: image, width, height, kind, vp_hx, vp_hy, vp_hw, hor_y0, hor_yW; the
// others may be absent or empty (focal_px and pp_x/pp_y give intrinsics when present).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vigil/core/vanishing_point.h"

namespace vigil {

struct GtImage {
  std::string image;
  int width = 0, height = 0;
  std::vector<VanishingPoint> vps;  // label Vertical or Horizontal (kind column)
  double horizonY0 = 0, horizonYW = 0;
  std::optional<double> focal, ppX, ppY;
};

// Throws InputError naming the file and the missing columns or the bad row.
std::vector<GtImage> readVpGroundTruth(const std::string& csvPath);

}  // namespace vigil
