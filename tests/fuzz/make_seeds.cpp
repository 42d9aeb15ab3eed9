// vigil-fuzz-seeds OUT: the seeds of the targets whose inputs vigil-cli does not write itself
// (make_seeds.sh adds the rest with vigil-cli): depth PNGs and PCD clouds of a rendered scene's
// geometry, a DiLiGenT-format object made from a simulated render (the real DiLiGenT files
// stay outside the repository), relay board scripts and option texts. Small on purpose.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fuzz_targets.h"
#include "vigil/hw/sim/render_set.h"

namespace fs = std::filesystem;
using vigil::fuzz::joinFiles;

namespace {

void put(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string png(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(".png", image, bytes);
  return std::string(bytes.begin(), bytes.end());
}

// The points of a render's depth buffer, as a sensor would give them.
std::vector<cv::Vec3f> points(const vigil::sim::RenderedSet& set) {
  std::vector<cv::Vec3f> out;
  const cv::Mat& d = set.buffers.depth;
  for (int v = 0; v < d.rows; v += 2)
    for (int u = 0; u < d.cols; u += 2)
      if (d.at<float>(v, u) > 0) out.push_back({(u - d.cols / 2.0f) * 0.01f, -(v - d.rows / 2.0f) * 0.01f, -d.at<float>(v, u)});
  return out;
}

// PCD as PCL writes it (pcl::io::savePCDFileASCII / Binary).
std::string pcd(const std::vector<cv::Vec3f>& p, bool binary) {
  std::string out = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  out += "WIDTH " + std::to_string(p.size()) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(p.size()) +
         "\nDATA " + (binary ? "binary\n" : "ascii\n");
  for (const cv::Vec3f& q : p) {
    if (binary) {
      out.append(reinterpret_cast<const char*>(&q[0]), 3 * sizeof(float));
    } else {
      char line[96];
      std::snprintf(line, sizeof line, "%g %g %g\n", q[0], q[1], q[2]);
      out += line;
    }
  }
  return out;
}

std::string cli(char option, const std::string& text) { return std::string(1, option) + text; }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: vigil-fuzz-seeds CORPUS_FOLDER\n";
    return 2;
  }
  const fs::path out = argv[1];
  vigil::sim::SceneOptions o;
  o.kind = vigil::sim::SceneKind::Board;
  o.width = 24, o.height = 16, o.noiseSigma = 1.0;
  const vigil::sim::RenderedSet set = vigil::sim::renderSet(o);

  // Depth PNG (millimetres, 16-bit) with vigil-cli planes' --intrinsics line.
  cv::Mat mm;
  set.buffers.depth.convertTo(mm, CV_16U, 1000.0);
  put(out / "depth_png/board_24x16", "24,24,11.5,7.5\n" + png(mm));
  put(out / "depth_png/board_half", "12,12,5.5,3.5\n" + png(mm(cv::Rect(0, 0, 12, 8)).clone()));

  const std::vector<cv::Vec3f> cloud = points(set);
  put(out / "pcd_cloud/board_ascii.pcd", pcd(cloud, false));
  put(out / "pcd_cloud/board_binary.pcd", pcd(cloud, true));

  // A DiLiGenT object: the render's two lights, its mask and normals.
  std::string directions, intensities;
  for (const auto& light : set.truth["lights"]) {
    const auto& d = light["direction"];
    directions += std::to_string(d[0].get<double>()) + " " + std::to_string(d[1].get<double>()) + " " +
                  std::to_string(d[2].get<double>()) + "\n";
    intensities += "1 1 1\n";
  }
  cv::Mat normals16, bgr;
  cv::cvtColor(set.buffers.normals, bgr, cv::COLOR_RGB2BGR);  // stored RGB = (x, y, z)
  bgr.convertTo(normals16, CV_16UC3, 65535.0 / 2.0, 65535.0 / 2.0);
  const cv::Mat mask = set.buffers.objectId > 0;
  put(out / "diligent_folder/board",
      joinFiles({directions, intensities, "001.png\n002.png\n", png(mask), png(normals16), png(set.lit[0]), png(set.lit[1])}));
  put(out / "diligent_folder/board_default_names",
      joinFiles({directions, intensities, "", png(mask), png(normals16), png(set.lit[0]), png(set.lit[1])}));

  // Relay boards: one good USBRelay2 answering every transfer in full, and two boards.
  std::string good = {1, 0, 9};
  good += "USBRelay2";
  good += std::string(1, 0);  // open succeeds
  for (int i = 0; i < 12; ++i) good += std::string(1, 0) + "ABCDE" + std::string(2, 0) + std::string(1, char(i & 3));
  put(out / "relay_replies/one_board", good);
  std::string two = {2, 0, 9};
  two += "USBRelay2";
  two += std::string(1, 1);
  two += std::string(1, 9) + "USBRelay8" + std::string(1, 0);
  for (int i = 0; i < 12; ++i) two += std::string(1, 0) + "QWERT" + std::string(2, 0) + std::string(1, char(i));
  put(out / "relay_replies/two_boards", two);

  // vigil-cli option texts as the README and tests give them.
  const std::vector<std::pair<std::string, std::string>> options = {
      {"roi", cli(0, "120,80,64,96")},         {"intrinsics", cli(1, "525,525,319.5,239.5")},
      {"vp", cli(2, "1640,480")},              {"vp_infinity", cli(2, "0.7,0.7,0")},
      {"ps_lights", cli(3, "44,92")},          {"ps_all", cli(3, "all")},
      {"light", cli(4, "-0.34,0,0.94")},       {"near_light", cli(4, "pos:-0.3,0,0")},
      {"list", cli(5, "1,2,3")}};
  for (const auto& [name, bytes] : options) put(out / "cli_options" / name, bytes);
  // Hostile names and notes as the security tests store them.
  put(out / "display_text/hostile", "<b>cam</b> \u202egpj.exe\u202c \x1b[31m\u05e9\u05dc\u05d5\u05dd\nnext\tline\x7f");
  put(out / "display_text/plain", "platform 2 north, caméra ①");
  std::cout << "seeds written to " << out.string() << "\n";
  return 0;
}
