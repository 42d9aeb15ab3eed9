// vigil-cli train-classifier: the thesis's tree classifier (object_classifier.h) trained on
// simulated station scenes, all five classes. Samples: the knife and umbrella scenes of
// sim_cases (held at -90..90°, loose rectangles), station scenes (the nearest bench and the
// held item) and furniture scenes (the target the rig is aimed at: a bench, a shelter or a
// dustbin at 3-15 m, in turn). Every case gives two samples, with the size in metres
// (calibrated) and without (-1), so the model serves both; both are scored apart. A quarter of
// the cases (every fourth knife/umbrella pair of each kind of scene, every fourth
// bench/shelter/dustbin triple of furniture scenes) are held out and scored. Same seed and
// count → the same model file.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgproc.hpp>

#include "command.h"
#include "sim_cases.h"
#include "vigil/classify/object_classifier.h"
#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"

namespace vigil::cli {
namespace {

struct Sample {
  ObjectFeatures features;
  ObjectClass objectClass = ObjectClass::Bench;
  bool heldOut = false;
  bool calibrated = false;  // the size features are in metres (else -1)
  const char* scene = "";   // the kind of scene it came from
};

// Distance over focal length at the object's visible pixels (the calibrated pixel size).
double metresPerPixel(const sim::RenderedSet& set, const cv::Mat& pixels) {
  std::vector<float> depth;
  for (int y = 0; y < pixels.rows; ++y)
    for (int x = 0; x < pixels.cols; ++x)
      if (pixels.at<std::uint8_t>(y, x)) depth.push_back(set.buffers.depth.at<float>(y, x));
  if (depth.empty()) return 0.0;
  std::nth_element(depth.begin(), depth.begin() + depth.size() / 2, depth.end());
  return depth[depth.size() / 2] / set.sim.camera.intrinsics().fx;
}

// Two samples (calibrated, not) of the object covering `pixels`, classified in a loose
// rectangle around them. False when the object is too small to analyse.
bool addObject(const sim::RenderedSet& set, const cv::Mat& pixels, ObjectClass c, bool heldOut,
               std::mt19937& rng, std::vector<Sample>& out) {
  const cv::Rect box = cv::boundingRect(pixels);
  if (box.width < 8 || box.height < 8) return false;
  const cv::Rect roi = looseRectangle(box, rng, set.ambient.size());
  if (roi.width < 8 || roi.height < 8) return false;
  RegionAnalysisOptions options;
  options.photometric = PhotometricOptions::policy();
  const RegionAnalysis a = analyseRegion({set.lit, set.ambient, set.sim.rig.lights}, roi, options);
  // Calibrated, and the same features without the size (computed once).
  const double mpp = metresPerPixel(set, pixels);
  const ObjectFeatures sized = describeObject(a, set.lit, set.ambient, mpp);
  const char* scene = sim::toString(set.sim.options.kind);
  out.push_back({sized, c, heldOut, mpp > 0.0, scene});
  out.push_back({sized.withoutSize(), c, heldOut, false, scene});
  return true;
}

int objectIdNamed(const sim::RenderedSet& set, const std::string& name) {
  for (int id = 1; id < 256; ++id)
    if (set.sim.scene.objectName(id) == name) return id;
  return 0;
}

// The samples of `count` knife, `count` umbrella, `count` station and 3 × `count` furniture
// scenes from `seed`.
std::vector<Sample> makeSamples(std::uint32_t seed, int count) {
  std::vector<Sample> out;
  int caseIndex = 0;
  for (const SimCase& c : makeSimCases(seed, count)) {
    if (c.kind == sim::SceneKind::Board) continue;
    const sim::RenderedSet set = sim::renderSet(sceneOptions(c, 640, 480, 2, 0.2, 2.0));
    std::mt19937 rng(c.rectSeed);
    // Knife and umbrella cases alternate: every fourth pair is held out (both classes).
    const bool heldOut = (caseIndex++ / 2) % 4 == 3;
    for (const sim::ItemTruth& t : set.sim.items)
      addObject(set, set.buffers.objectId == t.objectId, objectClassFromString(t.label), heldOut, rng, out);
  }
  for (int i = 0; i < count; ++i) {
    std::seed_seq seq{seed, static_cast<std::uint32_t>(i), 0x5354u};
    std::mt19937 rng(seq);
    sim::SceneOptions o;
    o.kind = sim::SceneKind::Station;
    o.seed = rng();
    o.item = i % 2 ? "umbrella" : "knife";
    // Full size: the benches stand metres away and are small in a 640×480 picture.
    const sim::RenderedSet set = sim::renderSet(o);
    const bool heldOut = (i / 2) % 4 == 3;  // a knife and an umbrella station of every four pairs
    for (const sim::ItemTruth& t : set.sim.items)
      addObject(set, set.buffers.objectId == t.objectId, objectClassFromString(t.label), heldOut, rng, out);
    // The nearest bench: the largest connected part of the benches' pixels.
    const int bench = objectIdNamed(set, "bench");
    if (bench == 0) continue;
    cv::Mat labels, stats, centroids;
    const cv::Mat benches = set.buffers.objectId == bench;
    const int n = cv::connectedComponentsWithStats(benches, labels, stats, centroids, 8, CV_32S);
    int largest = 0;
    for (int k = 1; k < n; ++k)
      if (largest == 0 || stats.at<int>(k, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = k;
    if (largest > 0) addObject(set, labels == largest, ObjectClass::Bench, heldOut, rng, out);
  }
  const char* furniture[3] = {"bench", "shelter", "dustbin"};
  for (int i = 0; i < 3 * count; ++i) {
    std::seed_seq seq{seed, static_cast<std::uint32_t>(i), 0x4655u};
    std::mt19937 rng(seq);
    sim::SceneOptions o;
    o.kind = sim::SceneKind::Furniture;
    o.seed = rng();
    o.item = furniture[i % 3];
    // Full size, as the station: a dustbin 15 m away is some 30 px wide.
    const sim::RenderedSet set = sim::renderSet(o);
    const bool heldOut = (i / 3) % 4 == 3;  // a bench, a shelter and a dustbin of every four triples
    const sim::ItemTruth& target = set.sim.items.at(0);
    addObject(set, set.buffers.objectId == target.objectId, objectClassFromString(target.label), heldOut,
              rng, out);
  }
  return out;
}

// Per class, the median of each feature over its calibrated samples: what tells the classes
// apart (the size in metres, the shape distances, the colour), for the reader of the JSON.
nlohmann::json featureMedians(const std::vector<Sample>& samples) {
  nlohmann::json out = nlohmann::json::object();
  for (int c = 0; c < kObjectClassCount; ++c) {
    nlohmann::json medians = nlohmann::json::object();
    for (int k = 0; k < ObjectFeatures::kCount; ++k) {
      std::vector<float> v;
      for (const Sample& s : samples)
        if (s.calibrated && static_cast<int>(s.objectClass) == c) v.push_back(s.features.values[k]);
      if (v.empty()) break;
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      medians[ObjectFeatures::names()[k]] = std::round(v[v.size() / 2] * 1000.0) / 1000.0;
    }
    if (!medians.empty()) out[toString(static_cast<ObjectClass>(c))] = medians;
  }
  return out;
}

// The folder of a file to write must exist: checked before the scenes are rendered (minutes).
void checkFolderOf(const std::string& file, const char* what) {
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder))
    throw OutputError(std::string("cannot write the ") + what + " " + file + ": folder " + folder.string() +
                      " does not exist");
}

// One line per sample: where it came from, its class, the tree's answer and its features.
void writeSamplesCsv(const std::string& path, const std::vector<Sample>& samples,
                     const std::vector<ObjectClass>& predicted) {
  std::ofstream csv(path);
  csv << "scene,class,part,calibrated,predicted";
  for (const char* n : ObjectFeatures::names()) csv << ',' << n;
  csv << '\n';
  for (size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    csv << s.scene << ',' << toString(s.objectClass) << ',' << (s.heldOut ? "held_out" : "train") << ','
        << (s.calibrated ? 1 : 0) << ',' << toString(predicted[i]);
    for (float v : s.features.values) csv << ',' << v;
    csv << '\n';
  }
  if (!csv.flush()) throw OutputError("cannot write the samples file " + path);
}

struct Score {
  std::map<std::string, std::map<std::string, int>> confusion;  // truth → predicted → count
  int count = 0, hits = 0;
  void add(ObjectClass truth, ObjectClass predicted) {
    ++confusion[toString(truth)][toString(predicted)];
    ++count;
    hits += truth == predicted;
  }
  double rate() const { return count ? static_cast<double>(hits) / count : 0.0; }
};

class TrainClassifierCommand : public Command {
 public:
  const char* name() const override { return "train-classifier"; }
  const char* description() const override {
    return "Train the object tree (bench, shelter, dustbin, knife, umbrella) on simulated scenes, or "
           "score a model with --evaluate";
  }

  void define(CLI::App& app) override {
    app.add_option("--out", out_, "Model file to write (YAML)");
    app.add_option("--seed", seed_, "Seed of the scenes, 0..4294967295 (default 1)");
    app.add_option("--count", count_,
                   "Scenes of each of knife, umbrella, station and of each furniture target (bench, "
                   "shelter, dustbin), 1..1000 (default 20)");
    app.add_option("--max-depth", maxDepth_, "Tree depth, 1..25 (default 8)");
    app.add_option("--evaluate", evaluate_, "Score this model on the scenes instead of training");
    app.add_option("--samples-csv", samplesCsv_,
                   "Also write every sample (scene, class, part, calibrated, predicted, features) as CSV");
    app.add_flag("--json", json_, "Print the result as JSON");
  }

  int run() override {
    const long long start = nowNanoseconds();
    checkInput(count_ >= 1 && count_ <= 1000, "--count must lie in 1..1000, got " + std::to_string(count_));
    checkInput(seed_ >= 0 && seed_ <= 4294967295LL,
               "--seed must lie in 0..4294967295, got " + std::to_string(seed_));
    checkInput(maxDepth_ >= 1 && maxDepth_ <= 25, "--max-depth must lie in 1..25, got " + std::to_string(maxDepth_));
    checkInput(out_.empty() != evaluate_.empty(), "give either --out (train) or --evaluate MODEL");
    // save() and the CSV writer still report a failed write.
    if (!out_.empty()) checkFolderOf(out_, "model file");
    if (!samplesCsv_.empty()) checkFolderOf(samplesCsv_, "samples file");
    // A model to score is read before the scenes are rendered: a bad file fails at once.
    const ObjectClassifier loaded = evaluate_.empty() ? ObjectClassifier() : ObjectClassifier::load(evaluate_);
    const std::vector<Sample> samples = makeSamples(static_cast<std::uint32_t>(seed_), count_);
    // Samples per class: split into training and held-out when training, all scored otherwise.
    nlohmann::json perClass = nlohmann::json::object();
    for (const Sample& s : samples) {
      nlohmann::json& c = perClass[toString(s.objectClass)];
      const char* part = !evaluate_.empty() ? "samples" : s.heldOut ? "held_out" : "train";
      if (c.is_null()) c = evaluate_.empty() ? nlohmann::json{{"train", 0}, {"held_out", 0}} : nlohmann::json{{"samples", 0}};
      c[part] = c[part].get<int>() + 1;
    }
    // Classes that no scene gave a sample of (none since the furniture scenes).
    nlohmann::json missing = nlohmann::json::array();
    for (int k = 0; k < kObjectClassCount; ++k)
      if (!perClass.contains(toString(static_cast<ObjectClass>(k)))) missing.push_back(toString(static_cast<ObjectClass>(k)));
    nlohmann::json out = {{"seed", seed_}, {"count", count_}, {"samples", samples.size()},
                          {"scenes", {{"knife", count_}, {"umbrella", count_}, {"station", count_},
                                      {"furniture", 3 * count_}}},
                          {"per_class", perClass}, {"features", ObjectFeatures::names()},
                          {"classes_not_rendered", missing},
                          {"feature_medians_calibrated", featureMedians(samples)}};
    std::vector<ObjectClass> answers;
    if (!evaluate_.empty()) {
      Score all, calibrated, uncalibrated;
      for (const Sample& s : samples) {
        const ObjectClass predicted = loaded.predict(s.features).objectClass;
        answers.push_back(predicted);
        all.add(s.objectClass, predicted);
        (s.calibrated ? calibrated : uncalibrated).add(s.objectClass, predicted);
      }
      out["model"] = evaluate_;
      out["accuracy"] = all.rate();
      out["confusion"] = all.confusion;
      out["accuracy_calibrated"] = calibrated.rate();
      out["accuracy_uncalibrated"] = uncalibrated.rate();
      out["confusion_uncalibrated"] = uncalibrated.confusion;
    } else {
      std::vector<ObjectFeatures> features;
      std::vector<ObjectClass> classes;
      for (const Sample& s : samples)
        if (!s.heldOut) features.push_back(s.features), classes.push_back(s.objectClass);
      TreeOptions options;
      options.maxDepth = maxDepth_;
      const ObjectClassifier tree = ObjectClassifier::train(features, classes, options);
      Score held, train, heldCalibrated, heldUncalibrated;
      for (const Sample& s : samples) {
        const ObjectClass predicted = tree.predict(s.features).objectClass;
        answers.push_back(predicted);
        (s.heldOut ? held : train).add(s.objectClass, predicted);
        if (s.heldOut) (s.calibrated ? heldCalibrated : heldUncalibrated).add(s.objectClass, predicted);
      }
      checkInput(held.count > 0, "no held-out samples: raise --count to at least 4");
      tree.save(out_);
      out["out"] = out_;
      out["train_accuracy"] = train.rate();
      out["held_out_accuracy"] = held.rate();
      out["held_out"] = held.count;
      out["confusion_held_out"] = held.confusion;
      out["held_out_accuracy_calibrated"] = heldCalibrated.rate();
      out["held_out_accuracy_uncalibrated"] = heldUncalibrated.rate();
      out["confusion_held_out_uncalibrated"] = heldUncalibrated.confusion;
    }
    if (!samplesCsv_.empty()) {
      writeSamplesCsv(samplesCsv_, samples, answers);
      out["samples_csv"] = samplesCsv_;
    }
    out["ms"] = millisecondsSince(start);
    if (json_) {
      printJson(out);
    } else if (evaluate_.empty()) {
      std::cout << "held-out accuracy " << out["held_out_accuracy"].get<double>() << " on "
                << out["held_out"].get<int>() << " samples; model written to " << out_ << std::endl;
    } else {
      std::cout << "accuracy " << out["accuracy"].get<double>() << " on " << samples.size()
                << " samples" << std::endl;
    }
    return 0;
  }

 private:
  std::string out_, evaluate_, samplesCsv_;
  long long seed_ = 1;
  int count_ = 20, maxDepth_ = 8;
  bool json_ = false;
};

std::unique_ptr<Command> makeTrainClassifierCommand() { return std::make_unique<TrainClassifierCommand>(); }
const CommandRegistration kRegistered(makeTrainClassifierCommand);

}  // namespace
}  // namespace vigil::cli
