// vigil-cli fcm: fuzzy C-means of an image's colours (engine/segment), fixed or automatic
// cluster count. --out writes the hard labels (0..c-1, largest cluster first) as an 8-bit
// PNG, only once everything succeeded.

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "command.h"
#include "vigil/core/error.h"
#include "vigil/segment/cluster_count.h"
#include "vigil/segment/fuzzy_cmeans.h"

namespace vigil::cli {
namespace {

cv::Mat readImage8(const std::string& path) {
  checkInput(std::filesystem::is_regular_file(path), "cannot read image \"" + path + "\": no such file");
  const cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  checkInput(!image.empty(), "cannot read image \"" + path + "\": not an image OpenCV can decode");
  return image;
}

// Writes a PNG all-or-nothing: encoded in memory, written next to the destination, renamed.
void writePngAtomically(const std::string& path, const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) throw OutputError("cannot encode " + path);
  const std::string temp = path + ".partial";
  {
    std::ofstream out(temp, std::ios::binary);
    if (!out) throw OutputError("cannot write \"" + path + "\" (check the folder exists and is writable)");
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      std::filesystem::remove(temp);
      throw OutputError("cannot write \"" + path + "\" (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp);
    throw OutputError("cannot write \"" + path + "\": " + ec.message());
  }
}

nlohmann::json centresJson(const std::vector<cv::Vec3d>& centres) {
  nlohmann::json out = nlohmann::json::array();
  for (const cv::Vec3d& c : centres) {
    auto r = [](double v) { return std::round(v * 1000.0) / 1000.0; };
    out.push_back({r(c[0]), r(c[1]), r(c[2])});
  }
  return out;
}

class FcmCommand : public Command {
 public:
  const char* name() const override { return "fcm"; }
  const char* description() const override {
    return "Fuzzy C-means of an image's colours (on its colour histogram); --clusters N or auto";
  }

  void define(CLI::App& app) override {
    app.add_option("image", image_, "8-bit colour or grey image")->required();
    app.add_option("--clusters", clusters_, "Number of clusters 1..255, or auto (2..10, Xie-Beni)")
        ->required();
    app.add_option("--m", m_, "Fuzzifier m > 1 (default 2)");
    app.add_option("--eps", eps_, "Stop when every centre moves less than eps relative (default 1e-4)");
    app.add_option("--seed", seed_, "Random seed of the k-means++ start, 0..4294967295 (default 1)");
    app.add_option("--max-iterations", maxIterations_, "Iteration limit (default 300)");
    app.add_option("--min-clusters", minClusters_, "auto: smallest count tried (default 2)");
    app.add_option("--max-clusters", maxClusters_, "auto: largest count tried (default 10)");
    app.add_option("--out", out_, "Write the hard labels (0..c-1) as an 8-bit PNG");
    app.add_flag("--json", json_, "Print a JSON summary");
  }

  int run() override {
    const long long start = nowNanoseconds();
    const bool automatic = clusters_ == "auto";
    int clusters = 0;
    if (!automatic) {
      std::size_t used = 0;
      try {
        clusters = std::stoi(clusters_, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      checkInput(used == clusters_.size() && used > 0,
                 "--clusters must be a number 1..255 or auto, got \"" + clusters_ + "\"");
      checkInput(clusters >= 1 && clusters <= 255,
                 "--clusters must lie in 1..255 (or be auto), got " + clusters_);
    }
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL,
               "seed must lie in 0..4294967295, got " + std::to_string(seed_));
    if (!out_.empty()) {
      const std::filesystem::path p(out_);
      checkInput(p.extension() == ".png", "--out must name a .png file, got \"" + out_ + "\"");
      const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : ".";
      checkInput(std::filesystem::is_directory(dir), "--out folder \"" + dir.string() + "\" does not exist");
    }
    segment::FcmOptions o;
    o.m = m_;
    o.eps = eps_;
    o.seed = static_cast<std::uint32_t>(seed_);
    o.maxIterations = maxIterations_;
    o.clusters = automatic ? 2 : clusters;
    o.check();
    const cv::Mat image = readImage8(image_);

    nlohmann::json j;
    segment::FcmResult r;
    if (automatic) {
      segment::AutoClusterOptions a;
      a.fcm = o;
      a.minClusters = minClusters_;
      a.maxClusters = maxClusters_;
      a.check();
      segment::AutoClusterResult ar = segment::fuzzyCMeansAuto(image, a);
      nlohmann::json candidates = nlohmann::json::array();
      for (const segment::ClusterCandidate& c : ar.candidates)
        candidates.push_back({{"clusters", c.clusters}, {"xie_beni", c.xieBeni}, {"jump", c.jump},
                              {"partition_coefficient", c.partitionCoefficient},
                              {"objective", c.objective}, {"iterations", c.iterations}});
      j["candidates"] = candidates;
      j["index"] = "xie-beni-jump";
      r = std::move(ar.fcm);
    } else {
      r = segment::fuzzyCMeans(image, o);
    }
    if (!out_.empty()) writePngAtomically(out_, r.labels);
    j["clusters"] = static_cast<int>(r.centres.size());
    j["centres"] = centresJson(r.centres);
    j["share"] = r.share;
    j["iterations"] = r.iterations;
    j["converged"] = r.converged;
    j["objective"] = r.objective;
    j["histogram_points"] = r.histogramPoints;
    j["exact_colours"] = r.exactColours;
    j["width"] = image.cols;
    j["height"] = image.rows;
    j["ms"] = millisecondsSince(start);
    if (json_) {
      printJson(j);
    } else {
      std::cout << r.centres.size() << " clusters in " << r.iterations << " iterations" << std::endl;
      for (const cv::Vec3d& c : r.centres)
        std::cout << "  BGR " << c[0] << " " << c[1] << " " << c[2] << std::endl;
    }
    return 0;
  }

 private:
  std::string image_, clusters_, out_;
  double m_ = 2.0, eps_ = 1e-4;
  long long seed_ = 1;
  int maxIterations_ = 300, minClusters_ = 2, maxClusters_ = 10;
  bool json_ = false;
};

std::unique_ptr<Command> makeFcmCommand() { return std::make_unique<FcmCommand>(); }
const CommandRegistration kRegistered(makeFcmCommand);

}  // namespace
}  // namespace vigil::cli
