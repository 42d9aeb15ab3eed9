#pragma once
// The thesis's future work (l.7072-7100): a tree classifier from an item's characteristics
// (shape distances, size in metres when calibrated, albedo, colour, texture) to its object
// class (bench, shelter, dustbin, knife, umbrella), and from the class to its function and
// functionality (table 28: the behaviour the object implies, normal and abnormal).
// cv::ml::DTrees, trained without cross-validation pruning so that training is deterministic
// (same samples in the same order → the same model file, byte for byte).
// Two trees: one for items whose size in metres is known (calibrated camera), one for items
// whose size is not. In a single tree the rows without a size (-1) sit beside those with one,
// so a split on the size is never much purer than one on colour or shape and the greedy
// search passes it by; yet the size is what tells a dustbin from a folded umbrella and a
// shelter from a bench (thesis l.6503: "shelters are usually bigger than benches, themselves
// usually bigger than bins").

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace cv::ml {
class DTrees;
}

namespace vigil {

struct RegionAnalysis;  // vigil/classify/region_analysis.h

enum class ObjectClass { Bench, Shelter, Dustbin, Knife, Umbrella };
constexpr int kObjectClassCount = 5;
const char* toString(ObjectClass c);  // "bench", "shelter", "dustbin", "knife", "umbrella"
// Throws InputError naming the known classes.
ObjectClass objectClassFromString(const std::string& name);

struct Functionality {
  std::string function;              // what the object is for
  std::vector<std::string> normal;   // behaviour around it that is expected
  std::vector<std::string> abnormal; // behaviour that should alert the operator
  std::string source;                // "thesis table 28" or "Vigil" (the thesis gives the bench only)
};
const Functionality& functionalityOf(ObjectClass c);

// The characteristics of the item found by analyseRegion, as the tree's input.
struct ObjectFeatures {
  static constexpr int kCount = 14;
  // The features' names, in order (also the model file's documentation).
  static const std::array<const char*, kCount>& names();
  std::array<float, kCount> values{};
  // The same object as seen by an uncalibrated camera: the size features -1, as
  // describeObject(..., 0) gives them.
  ObjectFeatures withoutSize() const;
};

// metresPerPixel: the size of one pixel at the item's distance (distance / focal length) when
// the camera is calibrated, 0 when not: the size features are then -1 (a value no real size
// takes; the shipped model is trained with both). images/ambient: the frames analyseRegion was
// given (colour and texture come from the ambient frame, else the mean lit frame).
ObjectFeatures describeObject(const RegionAnalysis& analysis, const std::vector<cv::Mat>& images,
                              const cv::Mat& ambient, double metresPerPixel);

struct ObjectPrediction {
  ObjectClass objectClass = ObjectClass::Bench;
  // Share of the training samples of the reached leaf that have this class (the tree's own
  // estimate; 1 for a pure leaf).
  double confidence = 0.0;
  const Functionality* functionality = nullptr;
};

struct TreeOptions {
  int maxDepth = 8;
  int minSampleCount = 4;
};

class ObjectClassifier {
 public:
  // Trains on samples (one per row) and their classes: the samples with a size (length_m >=
  // 0) make the sized tree, the others the unsized one. A part without samples makes no
  // tree (predict() then refuses objects of that part). Throws InputError on no samples, a
  // count mismatch or a part whose samples are all of one class.
  static ObjectClassifier train(const std::vector<ObjectFeatures>& samples,
                                const std::vector<ObjectClass>& classes,
                                const TreeOptions& options = {});
  // Throws InputError when the file is missing, unreadable, not a Vigil object tree or of the
  // earlier one-tree format.
  static ObjectClassifier load(const std::string& path);
  // Throws OutputError when the file cannot be written.
  void save(const std::string& path) const;

  ObjectPrediction predict(const ObjectFeatures& features) const;

  // Whether a sample's size is known (length_m >= 0): which tree predicts it.
  static bool sized(const ObjectFeatures& features);

  struct Tree {
    cv::Ptr<cv::ml::DTrees> tree;
    // Per leaf (node index): the share of each class among its training samples.
    std::vector<std::array<float, kObjectClassCount>> leafShares;
  };

 private:
  const Tree& treeFor(const ObjectFeatures& features) const;

  Tree sized_, unsized_;
};

}  // namespace vigil
