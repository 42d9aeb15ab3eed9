#include "vigil/classify/object_classifier.h"
#include "any_to_bgr8.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>

#include "vigil/classify/region_analysis.h"
#include "vigil/core/error.h"

namespace vigil {
namespace {

constexpr const char* kClassNames[kObjectClassCount] = {"bench", "shelter", "dustbin", "knife",
                                                        "umbrella"};
constexpr const char* kFormat = "vigil-object-tree-2";
constexpr const char* kOneTreeFormat = "vigil-object-tree-1";  // before the sized/unsized split
constexpr int kLengthFeature = 7;                                // length_m: -1 when not calibrated
constexpr int kWidthFeature = 8;                                 // width_m: the same

// The leaf a sample reaches, walking the tree as cv::ml does for ordered variables
// (value <= c goes left, "inversed" flips it). Every feature is ordered and always present.
int leafOf(const cv::ml::DTrees& tree, const ObjectFeatures& f) {
  const std::vector<cv::ml::DTrees::Node>& nodes = tree.getNodes();
  const std::vector<cv::ml::DTrees::Split>& splits = tree.getSplits();
  int n = tree.getRoots().at(0);
  while (nodes[n].split >= 0) {
    const cv::ml::DTrees::Split& s = splits[nodes[n].split];
    int dir = f.values[s.varIdx] <= s.c ? -1 : 1;
    if (s.inversed) dir = -dir;
    n = dir < 0 ? nodes[n].left : nodes[n].right;
  }
  return n;
}

cv::Mat toRows(const std::vector<ObjectFeatures>& samples) {
  cv::Mat rows(static_cast<int>(samples.size()), ObjectFeatures::kCount, CV_32F);
  for (size_t i = 0; i < samples.size(); ++i)
    for (int k = 0; k < ObjectFeatures::kCount; ++k) rows.at<float>(static_cast<int>(i), k) = samples[i].values[k];
  return rows;
}

}  // namespace

const char* toString(ObjectClass c) { return kClassNames[static_cast<int>(c)]; }

ObjectClass objectClassFromString(const std::string& name) {
  for (int k = 0; k < kObjectClassCount; ++k)
    if (name == kClassNames[k]) return static_cast<ObjectClass>(k);
  throw InputError("unknown object class \"" + name +
                   "\" (known: bench, shelter, dustbin, knife, umbrella)");
}

const Functionality& functionalityOf(ObjectClass c) {
  // The bench is the thesis's table 28; the others follow its reading ("the human behaviour
  // implied by the function of an object") for a station platform and are Vigil's.
  static const Functionality table[kObjectClassCount] = {
      {"a seat",
       {"someone sits on the bench", "a bag is placed on the bench"},
       {"someone is lying on the bench", "someone stands up on the bench",
        "a bag is abandoned on the bench"},
       "thesis table 28"},
      {"shelter from rain and wind while waiting",
       {"people wait inside the shelter"},
       {"someone climbs on the shelter", "a bag is abandoned in the shelter",
        "someone stays in the shelter long after the trains have gone"},
       "Vigil"},
      {"a bin for litter",
       {"someone throws litter into the dustbin"},
       {"a bag or parcel is left beside or inside the dustbin", "someone searches the dustbin"},
       "Vigil"},
      {"a blade for cutting",
       {},
       {"a knife is held or shown on the platform"},
       "Vigil"},
      {"protection from rain",
       {"an umbrella is carried folded or held open in the rain"},
       {"an umbrella is brandished like a weapon"},
       "Vigil"},
  };
  return table[static_cast<int>(c)];
}

const std::array<const char*, ObjectFeatures::kCount>& ObjectFeatures::names() {
  static const std::array<const char*, kCount> n = {
      "d_half_cylinder", "d_prism",  "d_cuboid",  "template_margin", "curvature",
      "valid_fraction",  "elongation", "length_m", "width_m",        "albedo",
      "chroma_b",        "chroma_g", "brightness", "texture"};
  return n;
}

ObjectFeatures ObjectFeatures::withoutSize() const {
  ObjectFeatures f = *this;
  f.values[kLengthFeature] = f.values[kWidthFeature] = -1.0f;
  return f;
}

ObjectFeatures describeObject(const RegionAnalysis& v, const std::vector<cv::Mat>& images,
                              const cv::Mat& ambient, double metresPerPixel) {
  checkInput(!images.empty() && !images[0].empty(), "no images to describe the object");
  checkInput(std::isfinite(metresPerPixel) && metresPerPixel >= 0.0,
             "metres per pixel must be >= 0 (0: not calibrated)");
  const cv::Rect whole(0, 0, images[0].cols, images[0].rows);
  checkInput(!v.patch.empty() && (v.patch & whole) == v.patch && v.item.mask.size() == v.patch.size(),
             "the analysis does not belong to these images (analyseRegion's patch and item)");
  ObjectFeatures f;
  auto d = [&](ShapeKind kind) {
    const auto it = v.fit.distances.find(kind);
    return it == v.fit.distances.end() ? 2.0f : static_cast<float>(it->second);
  };
  f.values[0] = d(ShapeKind::HalfCylinder);
  f.values[1] = d(ShapeKind::Prism);
  f.values[2] = d(ShapeKind::Cuboid);
  f.values[3] = static_cast<float>(v.fit.margin);
  f.values[4] = static_cast<float>(v.fit.curvature);
  f.values[5] = static_cast<float>(v.fit.validFraction);
  f.values[6] = static_cast<float>(v.item.length / std::max(1.0, v.item.width));
  f.values[kLengthFeature] = metresPerPixel > 0.0 ? static_cast<float>(v.item.length * metresPerPixel) : -1.0f;
  f.values[kWidthFeature] = metresPerPixel > 0.0 ? static_cast<float>(v.item.width * metresPerPixel) : -1.0f;

  const cv::Mat& item = v.item.mask;
  std::vector<float> albedo;
  if (!v.normals.mask.empty() && v.normals.mask.size() == item.size()) {
    for (int y = 0; y < item.rows; ++y)
      for (int x = 0; x < item.cols; ++x)
        if (item.at<std::uint8_t>(y, x) && v.normals.mask.at<std::uint8_t>(y, x))
          albedo.push_back(v.normals.albedo.at<float>(y, x));
  }
  if (!albedo.empty()) {
    std::nth_element(albedo.begin(), albedo.begin() + albedo.size() / 2, albedo.end());
    f.values[9] = albedo[albedo.size() / 2];
  }

  // Colour and texture from the frame without the lights (no cast shadows), else the lit mean.
  cv::Mat colour;
  if (!ambient.empty()) {
    detail::anyToBgr8(ambient(v.patch)).convertTo(colour, CV_32FC3);
  } else {
    colour = cv::Mat::zeros(v.patch.size(), CV_32FC3);
    for (const cv::Mat& im : images) {
      cv::Mat c;
      detail::anyToBgr8(im(v.patch)).convertTo(c, CV_32FC3);
      colour += c;
    }
    colour /= static_cast<double>(images.size());
  }
  if (cv::countNonZero(item) > 0) {
    const cv::Scalar mean = cv::mean(colour, item);
    const double sum = mean[0] + mean[1] + mean[2];
    f.values[10] = sum > 0.0 ? static_cast<float>(mean[0] / sum) : 1.0f / 3.0f;
    f.values[11] = sum > 0.0 ? static_cast<float>(mean[1] / sum) : 1.0f / 3.0f;
    f.values[12] = static_cast<float>(sum / 3.0 / 255.0);
    cv::Mat grey;
    cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
    cv::Scalar gm, gs;
    cv::meanStdDev(grey, gm, gs, item);
    f.values[13] = static_cast<float>(gs[0] / (gm[0] + 1.0));
  }
  return f;
}

namespace {

// One tree on these samples; an empty Tree when they hold fewer than two classes.
ObjectClassifier::Tree trainTree(const std::vector<ObjectFeatures>& samples,
                                 const std::vector<ObjectClass>& classes, const TreeOptions& options) {
  ObjectClassifier::Tree t;
  if (samples.empty()) return t;  // train() has refused parts of one class
  cv::Mat responses(static_cast<int>(classes.size()), 1, CV_32S);
  for (size_t i = 0; i < classes.size(); ++i) responses.at<int>(static_cast<int>(i)) = static_cast<int>(classes[i]);
  t.tree = cv::ml::DTrees::create();
  t.tree->setMaxDepth(options.maxDepth);
  t.tree->setMinSampleCount(options.minSampleCount);
  t.tree->setCVFolds(0);  // no cross-validation pruning: it draws from a global RNG
  t.tree->setUseSurrogates(false);
  t.tree->setUse1SERule(false);
  t.tree->setTruncatePrunedTree(false);
  t.tree->setMaxCategories(kObjectClassCount);
  cv::Mat varType(ObjectFeatures::kCount + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  varType.at<std::uint8_t>(ObjectFeatures::kCount) = cv::ml::VAR_CATEGORICAL;
  const cv::Ptr<cv::ml::TrainData> data = cv::ml::TrainData::create(
      toRows(samples), cv::ml::ROW_SAMPLE, responses, cv::noArray(), cv::noArray(), cv::noArray(), varType);
  checkInput(t.tree->train(data), "the tree could not be trained on these samples");
  // Through the file format and back: the node numbering the leaf shares refer to is then the
  // one every later load() rebuilds.
  {
    cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    out << "tree" << "{";
    t.tree->write(out);
    out << "}";
    const std::string text = out.releaseAndGetString();
    cv::FileStorage in(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    t.tree = cv::ml::DTrees::create();
    t.tree->read(in["tree"]);
  }
  // Class shares per leaf, from the training samples (the tree's confidence).
  const std::vector<cv::ml::DTrees::Node>& nodes = t.tree->getNodes();
  std::vector<std::array<int, kObjectClassCount>> counts(nodes.size(), std::array<int, kObjectClassCount>{});
  for (size_t i = 0; i < samples.size(); ++i) ++counts[leafOf(*t.tree, samples[i])][static_cast<int>(classes[i])];
  t.leafShares.assign(nodes.size(), std::array<float, kObjectClassCount>{});
  for (size_t n = 0; n < nodes.size(); ++n) {
    int total = 0;
    for (int k : counts[n]) total += k;
    for (int k = 0; k < kObjectClassCount && total > 0; ++k)
      t.leafShares[n][k] = static_cast<float>(counts[n][k]) / total;
  }
  return t;
}

void writeTree(cv::FileStorage& fs, const char* name, const ObjectClassifier::Tree& t) {
  if (t.tree.empty()) return;
  fs << name << "{";
  cv::Mat shares(static_cast<int>(t.leafShares.size()), kObjectClassCount, CV_32F);
  for (size_t n = 0; n < t.leafShares.size(); ++n)
    for (int k = 0; k < kObjectClassCount; ++k) shares.at<float>(static_cast<int>(n), k) = t.leafShares[n][k];
  fs << "leaf_shares" << shares;
  fs << "tree" << "{";
  t.tree->write(fs);
  fs << "}";
  fs << "}";
}

// An empty Tree when the file has none under this name.
ObjectClassifier::Tree readTree(const cv::FileNode& node, const std::string& path) {
  ObjectClassifier::Tree t;
  if (node.empty()) return t;
  t.tree = cv::ml::DTrees::create();
  try {
    t.tree->read(node["tree"]);
  } catch (const cv::Exception&) {
    throw InputError("model file " + path + " holds a damaged tree");
  }
  checkInput(!t.tree->getRoots().empty() && !t.tree->getNodes().empty(), "model file " + path + " holds no tree");
  cv::Mat shares;
  node["leaf_shares"] >> shares;
  checkInput(shares.type() == CV_32F && shares.cols == kObjectClassCount &&
                 shares.rows == static_cast<int>(t.tree->getNodes().size()),
             "model file " + path + " has leaf shares that do not match its tree");
  t.leafShares.resize(shares.rows);
  for (int n = 0; n < shares.rows; ++n)
    for (int k = 0; k < kObjectClassCount; ++k) t.leafShares[n][k] = shares.at<float>(n, k);
  return t;
}

}  // namespace

bool ObjectClassifier::sized(const ObjectFeatures& f) { return f.values[kLengthFeature] >= 0.0f; }

ObjectClassifier ObjectClassifier::train(const std::vector<ObjectFeatures>& samples,
                                         const std::vector<ObjectClass>& classes,
                                         const TreeOptions& options) {
  checkInput(!samples.empty(), "no training samples");
  checkInput(samples.size() == classes.size(), "as many classes as samples are needed");
  checkInput(options.maxDepth >= 1 && options.maxDepth <= 25, "tree depth must lie in 1..25");
  checkInput(options.minSampleCount >= 1, "minimum samples per node must be >= 1");
  std::vector<ObjectFeatures> part[2];
  std::vector<ObjectClass> partClasses[2];
  for (size_t i = 0; i < samples.size(); ++i) {
    const int k = sized(samples[i]) ? 0 : 1;
    part[k].push_back(samples[i]);
    partClasses[k].push_back(classes[i]);
  }
  // A part of one class would make no tree, and its objects would go to the other part's tree,
  // where a size of -1 falls below every size split: refused instead.
  for (int k = 0; k < 2; ++k) {
    if (partClasses[k].empty()) continue;
    const ObjectClass first = partClasses[k].front();
    const bool oneClass = std::all_of(partClasses[k].begin(), partClasses[k].end(),
                                      [first](ObjectClass c) { return c == first; });
    checkInput(!oneClass, std::string("the samples whose size ") + (k == 0 ? "is known" : "is unknown") +
                              " are all of one class (" + toString(first) +
                              "): each part needs at least two classes, or no samples");
  }
  ObjectClassifier c;
  c.sized_ = trainTree(part[0], partClasses[0], options);
  c.unsized_ = trainTree(part[1], partClasses[1], options);
  return c;  // at least one part had samples, so at least one tree
}

void ObjectClassifier::save(const std::string& path) const {
  checkInput(!sized_.tree.empty() || !unsized_.tree.empty(), "no trained tree to save");
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::WRITE);
  } catch (const cv::Exception&) {
  }
  if (!fs.isOpened()) throw OutputError("cannot write the model file " + path);
  fs << "format" << kFormat;
  fs << "features" << "[";
  for (const char* n : ObjectFeatures::names()) fs << n;
  fs << "]";
  fs << "classes" << "[";
  for (const char* n : kClassNames) fs << n;
  fs << "]";
  writeTree(fs, "sized", sized_);
  writeTree(fs, "unsized", unsized_);
  fs.release();
}

ObjectClassifier ObjectClassifier::load(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception&) {
    throw InputError("model file " + path + " is not a readable YAML/XML file");
  }
  checkInput(fs.isOpened(), "cannot read the model file " + path);
  const std::string format = static_cast<std::string>(fs["format"]);
  checkInput(format != kOneTreeFormat, "model file " + path + " is an earlier one-tree Vigil object tree (" +
                                           kOneTreeFormat + "): train it again with vigil-cli train-classifier");
  checkInput(format == kFormat, "model file " + path + " is not a Vigil object tree (" + kFormat + ")");
  const cv::FileNode features = fs["features"];
  checkInput(features.isSeq() && static_cast<int>(features.size()) == ObjectFeatures::kCount,
             "model file " + path + " was trained on other features");
  for (int k = 0; k < ObjectFeatures::kCount; ++k)
    checkInput(static_cast<std::string>(features[k]) == ObjectFeatures::names()[k],
               "model file " + path + " was trained on other features");
  ObjectClassifier c;
  c.sized_ = readTree(fs["sized"], path);
  c.unsized_ = readTree(fs["unsized"], path);
  checkInput(!c.sized_.tree.empty() || !c.unsized_.tree.empty(), "model file " + path + " holds no tree");
  return c;
}

const ObjectClassifier::Tree& ObjectClassifier::treeFor(const ObjectFeatures& f) const {
  // Never the other part's tree: there a size of -1 (or a real one) means nothing.
  const Tree& own = sized(f) ? sized_ : unsized_;
  checkInput(!own.tree.empty(), sized(f) ? "the object tree was trained without objects of known size (in metres)"
                                         : "the object tree was trained without objects of unknown size");
  return own;
}

ObjectPrediction ObjectClassifier::predict(const ObjectFeatures& features) const {
  checkInput(!sized_.tree.empty() || !unsized_.tree.empty(), "the object tree is not trained or loaded");
  const Tree& t = treeFor(features);
  ObjectPrediction p;
  const int leaf = leafOf(*t.tree, features);
  const int label = cvRound(t.tree->getNodes()[leaf].value);
  checkInput(label >= 0 && label < kObjectClassCount, "the object tree gave an unknown class");
  p.objectClass = static_cast<ObjectClass>(label);
  p.confidence = t.leafShares[leaf][label];
  p.functionality = &functionalityOf(p.objectClass);
  return p;
}

}  // namespace vigil
