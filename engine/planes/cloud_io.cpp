// The one file of the engine that includes PCL (its headers cost seconds per translation
// unit): PCD and PLY reading. Depth PNGs go through OpenCV, the labelled PLY is written here.
#include "vigil/planes/cloud_io.h"

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "vigil/core/error.h"

namespace vigil::planes {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

std::vector<Eigen::Vector3f> finitePoints(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(cloud.size());
  for (const pcl::PointXYZ& p : cloud.points)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) out.emplace_back(p.x, p.y, p.z);
  return out;
}

// PCL 1.13's PCD reader crashes on some malformed files (plain text, for one), so the header
// is checked here first: the fields x, y, z with their sizes, types and counts, a positive
// width × height matching POINTS, a known DATA kind, and for binary data enough bytes.
struct PcdLayout {
  std::string data;                      // ascii, binary, binary_compressed
  std::vector<std::string> names;        // FIELDS
  std::vector<long long> counts;         // COUNT per field
  long long points = 0;
  std::streamoff headerBytes = 0;
};

PcdLayout checkPcdHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  checkInput(static_cast<bool>(in), "cannot read the point cloud " + path);
  const std::string bad = "point cloud " + path + " is not a readable pcd file: ";
  std::map<std::string, std::vector<std::string>> fields;
  std::string line;
  std::string data;
  for (int n = 0; n < 64 && data.empty() && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    std::vector<std::string> values;
    while (words >> word) values.push_back(word);
    static const char* const kKeys[] = {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    checkInput(std::find_if(std::begin(kKeys), std::end(kKeys), [&](const char* k) { return key == k; }) != std::end(kKeys),
               bad + "unexpected header line \"" + line.substr(0, 40) + "\"");
    checkInput(!values.empty(), bad + key + " has no value");
    fields[key] = values;
    if (key == "DATA") data = values.front();
  }
  checkInput(!data.empty(), bad + "no DATA line in the header");
  checkInput(data == "ascii" || data == "binary" || data == "binary_compressed", bad + "unknown DATA kind " + data);
  for (const char* k : {"FIELDS", "SIZE", "TYPE", "WIDTH"}) checkInput(fields.count(k) == 1, bad + "no " + k + " line");
  const std::vector<std::string>& names = fields["FIELDS"];
  for (const char* axis : {"x", "y", "z"})
    checkInput(std::find(names.begin(), names.end(), axis) != names.end(), bad + "no field " + axis);
  checkInput(fields["SIZE"].size() == names.size() && fields["TYPE"].size() == names.size() &&
                 (!fields.count("COUNT") || fields["COUNT"].size() == names.size()),
             bad + "FIELDS, SIZE, TYPE and COUNT differ in length");
  auto positive = [&](const std::string& text, const std::string& what) {
    std::size_t used = 0;
    long long v = 0;
    try {
      v = std::stoll(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    checkInput(used == text.size() && v > 0 && v <= 100000000, bad + what + " \"" + text + "\" is not a positive count");
    return v;
  };
  PcdLayout layout;
  long long row = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const long long size = positive(fields["SIZE"][i], "SIZE");
    const long long count = fields.count("COUNT") ? positive(fields["COUNT"][i], "COUNT") : 1;
    layout.counts.push_back(count);
    const std::string& type = fields["TYPE"][i];
    checkInput(type == "F" || type == "I" || type == "U", bad + "unknown TYPE " + type);
    checkInput(size == 1 || size == 2 || size == 4 || size == 8, bad + "SIZE " + fields["SIZE"][i] + " is not 1, 2, 4 or 8");
    row += size * count;
  }
  const long long width = positive(fields["WIDTH"].front(), "WIDTH");
  const long long height = fields.count("HEIGHT") ? positive(fields["HEIGHT"].front(), "HEIGHT") : 1;
  checkInput(width * height <= 100000000, bad + "more than 100 million points");
  if (fields.count("POINTS"))
    checkInput(positive(fields["POINTS"].front(), "POINTS") == width * height, bad + "POINTS is not WIDTH × HEIGHT");
  layout.data = data;
  layout.names = names;
  layout.points = width * height;
  layout.headerBytes = in.tellg();
  if (data == "binary") {
    in.seekg(0, std::ios::end);
    const std::streamoff bytes = in.tellg() - layout.headerBytes;
    checkInput(layout.headerBytes >= 0 && bytes >= layout.points * row, bad + "the binary data is shorter than its header says");
  }
  return layout;
}

// ASCII PCD data read here, strictly (PCL's reader takes words that are not numbers as 0):
// one line per point with every field's values, x, y and z numbers (nan allowed).
std::vector<Eigen::Vector3f> readAsciiPcd(const std::string& path, const PcdLayout& layout) {
  const std::string bad = "point cloud " + path + " is not a readable pcd file: ";
  std::ifstream in(path, std::ios::binary);
  in.seekg(layout.headerBytes);
  long long perLine = 0;
  std::array<long long, 3> at{-1, -1, -1};
  for (std::size_t i = 0; i < layout.names.size(); ++i) {
    for (int a = 0; a < 3; ++a)
      if (layout.names[i] == std::string(1, static_cast<char>('x' + a))) at[static_cast<std::size_t>(a)] = perLine;
    perLine += layout.counts[i];
  }
  std::vector<Eigen::Vector3f> out;
  out.reserve(static_cast<std::size_t>(layout.points));
  std::string line;
  std::vector<std::string> words;
  for (long long n = 0; n < layout.points; ++n) {
    checkInput(static_cast<bool>(std::getline(in, line)),
               bad + "the data ends after " + std::to_string(n) + " of " + std::to_string(layout.points) + " points");
    std::istringstream parts(line);
    words.clear();
    for (std::string w; parts >> w;) words.push_back(w);
    checkInput(static_cast<long long>(words.size()) == perLine,
               bad + "point " + std::to_string(n + 1) + " has " + std::to_string(words.size()) + " values, " +
                   std::to_string(perLine) + " expected");
    Eigen::Vector3f p;
    for (int a = 0; a < 3; ++a) {
      const std::string& w = words[static_cast<std::size_t>(at[static_cast<std::size_t>(a)])];
      std::size_t used = 0;
      float v = 0;
      try {
        v = std::stof(w, &used);
      } catch (const std::out_of_range&) {
        v = std::numeric_limits<float>::infinity(), used = w.size();  // dropped as not finite
      } catch (const std::exception&) {
        used = 0;
      }
      checkInput(used == w.size(), bad + "point " + std::to_string(n + 1) + " has \"" + w.substr(0, 20) + "\" for " +
                                       static_cast<char>('x' + a));
      p[a] = v;
    }
    if (p.allFinite()) out.push_back(p);
  }
  return out;
}

// Bytes of one PLY scalar property type; 0 for a name PLY does not have.
std::size_t plyTypeBytes(const std::string& type) {
  static const std::map<std::string, std::size_t> sizes = {
      {"char", 1},   {"uchar", 1},  {"int8", 1},    {"uint8", 1},   {"short", 2},  {"ushort", 2},
      {"int16", 2},  {"uint16", 2}, {"int", 4},     {"uint", 4},    {"int32", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

// PLY headers are checked for a vertex element with x, y and z (PCL reads the others as 0),
// and every element's count against the bytes the file holds: PCL allocates count × size
// before reading, so "element vertex -384" (found by fuzzing: read as 2^64 - 384) asked for
// 48 GB.
void checkPlyHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bad = "point cloud " + path + " is not a readable ply file: ";
  std::string line;
  checkInput(std::getline(in, line) && (line == "ply" || line == "ply\r"), bad + "it does not start with \"ply\"");
  bool inVertex = false, ended = false, format = false, binary = false;
  std::set<std::string> axes;
  struct Element {
    unsigned long long count = 0;
    std::size_t bytes = 0, properties = 0;  // bytes: the least one element takes in binary
  };
  std::vector<Element> elements;
  for (int n = 0; n < 256 && !ended && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key, a, b, c;
    words >> key >> a >> b >> c;
    if (key == "format") {
      format = true;
      binary = a != "ascii";
    }
    if (key == "element") {
      inVertex = a == "vertex";
      checkInput(!b.empty() && b.size() <= 12 && std::all_of(b.begin(), b.end(), [](char ch) { return ch >= '0' && ch <= '9'; }),
                 bad + "element " + a + " has no count of 0 .. 999999999999");
      elements.push_back({std::stoull(b), 0, 0});
    }
    if (key == "property") {
      checkInput(!elements.empty(), bad + "a property before any element");
      // "property list <count type> <item type> <name>": at least its count.
      const std::size_t size = plyTypeBytes(a == "list" ? b : a);
      checkInput(size > 0, bad + "property type \"" + (a == "list" ? b : a) + "\" is not a PLY type");
      elements.back().bytes += size;
      elements.back().properties += 1;
      if (inVertex && a != "list") axes.insert(b);
    }
    if (key == "end_header") ended = true;
  }
  checkInput(format, bad + "no format line");
  checkInput(ended, bad + "no end_header line");
  for (const char* axis : {"x", "y", "z"}) checkInput(axes.count(axis) == 1, bad + "its vertices have no " + axis);
  // What the body must hold at least: binary, every element's bytes; ASCII, one character
  // per value (a digit, or the separator after it).
  const std::streamoff bodyStart = in.tellg();
  in.seekg(0, std::ios::end);
  const unsigned long long body = static_cast<unsigned long long>(std::max<std::streamoff>(0, in.tellg() - bodyStart));
  unsigned long long needed = 0;
  for (const Element& e : elements) {
    const unsigned long long per = binary ? e.bytes : e.properties;
    checkInput(per == 0 || e.count <= body / per, bad + "its header announces more data than the file holds");
    needed += e.count * per;
    checkInput(needed <= body, bad + "its header announces more data than the file holds");
  }
}

std::vector<Eigen::Vector3f> loadDepthPng(const std::string& path, const std::optional<DepthIntrinsics>& k) {
  checkInput(k.has_value(), "depth image " + path + " needs the camera's intrinsics (--intrinsics fx,fy,cx,cy)");
  checkInput(std::isfinite(k->fx) && std::isfinite(k->fy) && k->fx > 0 && k->fy > 0 && std::isfinite(k->cx) &&
                 std::isfinite(k->cy),
             "the intrinsics need positive focal lengths and a finite principal point");
  const cv::Mat depth = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  checkInput(!depth.empty(), "cannot read the depth image " + path);
  checkInput(depth.type() == CV_16UC1, "depth image " + path + " is not a 16-bit single-channel PNG (millimetres)");
  std::vector<Eigen::Vector3f> out;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const std::uint16_t mm = depth.at<std::uint16_t>(v, u);
      if (mm == 0) continue;  // no reading
      const double z = mm / 1000.0;
      const Eigen::Vector3f p(static_cast<float>((u - k->cx) * z / k->fx), static_cast<float>(-(v - k->cy) * z / k->fy),
                              static_cast<float>(-z));
      // Dropped like the other formats' non-finite points: a principal point like 3e300
      // (found by fuzzing) gives coordinates beyond a float.
      if (p.allFinite()) out.push_back(p);
    }
  return out;
}

// Binary PCD and PLY files, once their headers passed the checks above.
std::vector<Eigen::Vector3f> readWithPcl(const std::string& path, const std::string& ext) {
  // PCL reports its parsing problems on stderr itself; the caller says it in one line.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  int status = -1;
  try {
    status = ext == ".pcd" ? pcl::io::loadPCDFile(path, cloud) : pcl::io::loadPLYFile(path, cloud);
  } catch (const std::exception& e) {
    throw InputError("point cloud " + path + " is not a readable " + ext.substr(1) + " file (" + e.what() + ")");
  }
  checkInput(status >= 0, "point cloud " + path + " is not a readable " + ext.substr(1) + " file");
  return finitePoints(cloud);
}

}  // namespace

std::vector<Eigen::Vector3f> loadCloud(const std::string& path, const std::optional<DepthIntrinsics>& intrinsics) {
  checkInput(std::filesystem::is_regular_file(path), "point cloud " + path + " does not exist or is not a file");
  const std::string ext = lowerExtension(path);
  std::vector<Eigen::Vector3f> points;
  if (ext == ".png") {
    points = loadDepthPng(path, intrinsics);
  } else {
    checkInput(ext == ".pcd" || ext == ".ply",
               "point cloud " + path + ": unknown format (use .pcd, .ply or a 16-bit depth .png)");
    checkInput(!intrinsics, "--intrinsics is for depth images; " + path + " holds 3D points already");
    if (ext == ".pcd") {
      const PcdLayout layout = checkPcdHeader(path);
      points = layout.data == "ascii" ? readAsciiPcd(path, layout) : readWithPcl(path, ext);
    } else {
      checkPlyHeader(path);
      points = readWithPcl(path, ext);
    }
  }
  checkInput(!points.empty(), "point cloud " + path + " holds no finite point");
  return points;
}

void writeLabelledPly(const std::string& path, const std::vector<Eigen::Vector3f>& points,
                      const std::vector<int>& labels) {
  checkInput(labels.size() == points.size(), "one label per point is needed");
  // Distinct hues for the first planes, then repeated; grey for points on no plane.
  static const std::array<std::array<int, 3>, 10> kColours = {{{230, 25, 75}, {60, 180, 75}, {255, 225, 25},
                                                               {0, 130, 200}, {245, 130, 48}, {145, 30, 180},
                                                               {70, 240, 240}, {240, 50, 230}, {210, 245, 60},
                                                               {250, 190, 212}}};
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(folder))
    throw OutputError("cannot write " + path + ": folder " + folder.string() + " does not exist");
  const std::filesystem::path temporary = folder / ("." + target.filename().string() + ".partial");
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError("cannot write " + path);
    out << "ply\nformat ascii 1.0\ncomment Vigil planes: one colour per plane, grey for none\n"
        << "element vertex " << points.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::array<int, 3> c =
          labels[i] < 0 ? std::array<int, 3>{128, 128, 128} : kColours[static_cast<std::size_t>(labels[i]) % kColours.size()];
      out << points[i].x() << ' ' << points[i].y() << ' ' << points[i].z() << ' ' << c[0] << ' ' << c[1] << ' '
          << c[2] << '\n';
    }
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw OutputError("cannot write " + path + " (disk full?)");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw OutputError("cannot write " + path);
  }
}

}  // namespace vigil::planes
