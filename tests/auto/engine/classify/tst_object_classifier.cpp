// The object tree (thesis future work): training on separable features recovers the classes,
// confidence from the leaf shares, a save/load round trip keeps every prediction and the file
// bytes, samples with a size go to the sized tree and the others to the unsized one, bad model
// files are named, and the functionality table follows the thesis (table 28).

#include <gtest/gtest.h>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "vigil/classify/object_classifier.h"
#include "vigil/core/error.h"

namespace vigil {
namespace {

// Features of a class drawn around its own centre: benches are long and flat, knives small
// and flat, umbrellas small and curved.
ObjectFeatures draw(ObjectClass c, std::mt19937& rng) {
  std::normal_distribution<float> n(0.0f, 0.02f);
  ObjectFeatures f;
  const bool curved = c == ObjectClass::Umbrella;
  f.values = {curved ? 0.05f : 0.4f, 0.3f, curved ? 0.4f : 0.03f, 0.5f, curved ? 0.9f : 0.0f,
              0.9f, c == ObjectClass::Bench ? 3.0f : 6.0f, c == ObjectClass::Bench ? 1.8f : 0.3f,
              c == ObjectClass::Bench ? 0.5f : 0.05f, 0.5f, 0.3f, 0.35f, 0.4f, 0.1f};
  for (float& v : f.values) v += n(rng);
  return f;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ObjectClassifier, LearnsSeparableClassesAndRoundTrips) {
  std::mt19937 rng(3);
  std::vector<ObjectFeatures> x;
  std::vector<ObjectClass> y;
  const ObjectClass kinds[] = {ObjectClass::Bench, ObjectClass::Knife, ObjectClass::Umbrella};
  for (int i = 0; i < 60; ++i) {
    x.push_back(draw(kinds[i % 3], rng));
    y.push_back(kinds[i % 3]);
  }
  const ObjectClassifier tree = ObjectClassifier::train(x, y);
  std::mt19937 test(11);
  for (int i = 0; i < 30; ++i) {
    const ObjectPrediction p = tree.predict(draw(kinds[i % 3], test));
    EXPECT_EQ(p.objectClass, kinds[i % 3]);
    EXPECT_GT(p.confidence, 0.5);
    EXPECT_LE(p.confidence, 1.0);
    ASSERT_NE(p.functionality, nullptr);
  }
  const std::string a = ::testing::TempDir() + "vigil_tree_a.yml", b = ::testing::TempDir() + "vigil_tree_b.yml";
  tree.save(a);
  ObjectClassifier::train(x, y).save(b);
  EXPECT_EQ(slurp(a), slurp(b));  // deterministic training
  const ObjectClassifier loaded = ObjectClassifier::load(a);
  for (const ObjectFeatures& f : x) {
    EXPECT_EQ(loaded.predict(f).objectClass, tree.predict(f).objectClass);
    EXPECT_FLOAT_EQ(loaded.predict(f).confidence, tree.predict(f).confidence);
  }
  std::remove(a.c_str());
  std::remove(b.c_str());
}

// A dustbin and a folded umbrella that only their size tells apart when it is known; without
// it, only their colour (chroma_b, index 10), which the sized samples do not follow.
ObjectFeatures sizedOrNot(ObjectClass c, bool sized, bool colourSaysDustbin, std::mt19937& rng) {
  std::normal_distribution<float> n(0.0f, 0.02f);
  ObjectFeatures f;
  f.values = {0.1f, 0.4f, 0.3f, 0.7f, 0.6f, 0.9f, 4.0f, -1.0f, -1.0f, 0.4f, 0.3f, 0.33f, 0.2f, 0.15f};
  for (float& v : f.values) v += n(rng);
  const bool dustbin = c == ObjectClass::Dustbin;
  if (sized) {
    f.values[7] = (dustbin ? 0.9f : 0.65f) + n(rng);
    f.values[8] = (dustbin ? 0.45f : 0.07f) + n(rng);
  } else {
    f.values[7] = f.values[8] = -1.0f;
  }
  f.values[10] = (colourSaysDustbin ? 0.2f : 0.45f) + n(rng);
  return f;
}

TEST(ObjectClassifier, SizedSamplesGoToTheSizedTree) {
  std::mt19937 rng(5);
  std::vector<ObjectFeatures> x;
  std::vector<ObjectClass> y;
  const ObjectClass kinds[] = {ObjectClass::Dustbin, ObjectClass::Umbrella};
  for (int i = 0; i < 80; ++i) {
    const ObjectClass c = kinds[i % 2];
    // Sized: the colour is drawn at random; unsized: the colour follows the class.
    x.push_back(sizedOrNot(c, true, rng() % 2 == 0, rng));
    y.push_back(c);
    x.push_back(sizedOrNot(c, false, c == ObjectClass::Dustbin, rng));
    y.push_back(c);
  }
  const ObjectClassifier tree = ObjectClassifier::train(x, y);
  std::mt19937 test(17);
  for (int i = 0; i < 40; ++i) {
    const ObjectClass c = kinds[i % 2];
    // The colour lies here: only the size (sized tree) gives the class.
    const ObjectFeatures lying = sizedOrNot(c, true, c != ObjectClass::Dustbin, test);
    EXPECT_TRUE(ObjectClassifier::sized(lying));
    EXPECT_EQ(tree.predict(lying).objectClass, c) << i;
    const ObjectFeatures unsized = sizedOrNot(c, false, c == ObjectClass::Dustbin, test);
    EXPECT_FALSE(ObjectClassifier::sized(unsized));
    EXPECT_EQ(tree.predict(unsized).objectClass, c) << i;
  }
  // Both trees go into the file and come back.
  const std::string path = ::testing::TempDir() + "vigil_tree_sized.yml";
  tree.save(path);
  const std::string text = slurp(path);
  EXPECT_NE(text.find("sized:"), std::string::npos);
  EXPECT_NE(text.find("unsized:"), std::string::npos);
  const ObjectClassifier loaded = ObjectClassifier::load(path);
  for (const ObjectFeatures& f : x) EXPECT_EQ(loaded.predict(f).objectClass, tree.predict(f).objectClass);
  std::remove(path.c_str());

  // Unsized samples of one class only would make no tree: refused, naming the part.
  std::vector<ObjectFeatures> x2;
  std::vector<ObjectClass> y2;
  for (size_t i = 0; i < x.size(); ++i)
    if (ObjectClassifier::sized(x[i]) || y[i] == ObjectClass::Dustbin) x2.push_back(x[i]), y2.push_back(y[i]);
  try {
    ObjectClassifier::train(x2, y2);
    ADD_FAILURE() << "a one-class part was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("size is unknown are all of one class (dustbin)"), std::string::npos) << e.what();
  }
  // Sized samples only: one tree, and an object of unknown size is refused, not given to it.
  std::vector<ObjectFeatures> x3;
  std::vector<ObjectClass> y3;
  for (size_t i = 0; i < x.size(); ++i)
    if (ObjectClassifier::sized(x[i])) x3.push_back(x[i]), y3.push_back(y[i]);
  const ObjectClassifier sizedOnly = ObjectClassifier::train(x3, y3);
  const ObjectFeatures bin = sizedOrNot(ObjectClass::Dustbin, true, false, test);
  EXPECT_EQ(sizedOnly.predict(bin).objectClass, ObjectClass::Dustbin);
  EXPECT_THROW(sizedOnly.predict(sizedOrNot(ObjectClass::Umbrella, false, false, test)), InputError);
  sizedOnly.save(path);
  EXPECT_EQ(slurp(path).find("unsized:"), std::string::npos);
  EXPECT_EQ(ObjectClassifier::load(path).predict(bin).objectClass, ObjectClass::Dustbin);
  std::remove(path.c_str());
}

TEST(ObjectClassifier, BadInputIsNamed) {
  EXPECT_THROW(ObjectClassifier::train({}, {}), InputError);
  std::mt19937 rng(1);
  EXPECT_THROW(ObjectClassifier::train({draw(ObjectClass::Knife, rng)}, {ObjectClass::Knife}), InputError);
  EXPECT_THROW(ObjectClassifier::load(::testing::TempDir() + "no_such_tree.yml"), InputError);
  const std::string junk = ::testing::TempDir() + "vigil_junk.yml";
  std::ofstream(junk) << "%YAML:1.0\n---\nformat: something-else\n";
  try {
    ObjectClassifier::load(junk);
    ADD_FAILURE() << "a foreign file loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a Vigil object tree"), std::string::npos) << e.what();
  }
  std::ofstream(junk) << "%YAML:1.0\n---\nformat: vigil-object-tree-1\n";
  try {
    ObjectClassifier::load(junk);
    ADD_FAILURE() << "a one-tree file loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("train it again"), std::string::npos) << e.what();
  }
  std::ofstream(junk) << "not yaml at all: [";
  EXPECT_THROW(ObjectClassifier::load(junk), InputError);
  std::remove(junk.c_str());
  EXPECT_THROW(objectClassFromString("sofa"), InputError);
}

TEST(ObjectClassifier, FunctionalityFollowsTheThesis) {
  const Functionality& bench = functionalityOf(ObjectClass::Bench);
  EXPECT_EQ(bench.source, "thesis table 28");
  EXPECT_EQ(bench.function, "a seat");
  ASSERT_EQ(bench.normal.size(), 2u);
  ASSERT_EQ(bench.abnormal.size(), 3u);
  EXPECT_NE(bench.abnormal[0].find("lying"), std::string::npos);
  for (int k = 0; k < kObjectClassCount; ++k) {
    const ObjectClass c = static_cast<ObjectClass>(k);
    EXPECT_EQ(objectClassFromString(toString(c)), c);
    EXPECT_FALSE(functionalityOf(c).abnormal.empty()) << toString(c);
  }
}

}  // namespace
}  // namespace vigil
