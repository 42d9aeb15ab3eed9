// The object tree (thesis future work): training on separable features recovers the classes,
// confidence from the leaf shares, a save/load round trip keeps every prediction and the file
// bytes, bad model files are named, and the functionality table follows the thesis (table 28).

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
