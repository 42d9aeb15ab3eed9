// Replays every fuzz corpus file (seeds and the inputs of crashes found and fixed) through
// the same entry points the libFuzzer targets call, under the project's normal compiler, so
// a regression fails CI without clang. VIGIL_FUZZ_CORPUS is tests/fuzz/corpus.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>

#include "fuzz_targets.h"

namespace fs = std::filesystem;

namespace vigil::fuzz {
// gtest names the parameter by its target in failure messages.
void PrintTo(const Target& target, std::ostream* out) { *out << target.name; }
}  // namespace vigil::fuzz

namespace {

std::vector<std::uint8_t> readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class CorpusReplay : public ::testing::TestWithParam<vigil::fuzz::Target> {};

TEST_P(CorpusReplay, EveryFileIsRefusedOrReadWithoutBreakingAContract) {
  const vigil::fuzz::Target target = GetParam();
  const fs::path folder = fs::path(VIGIL_FUZZ_CORPUS) / target.name;
  ASSERT_TRUE(fs::is_directory(folder)) << folder << " is missing: every target has a seed corpus";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 2u) << folder << " holds too few seeds";
  for (const fs::path& file : files) {
    const std::vector<std::uint8_t> bytes = readAll(file);
    try {
      target.run(bytes.data(), bytes.size());
    } catch (const std::exception& e) {
      ADD_FAILURE() << target.name << ": " << file.filename() << " escaped as " << e.what();
    } catch (...) {
      ADD_FAILURE() << target.name << ": " << file.filename() << " threw something that is not an exception";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzz, CorpusReplay, ::testing::ValuesIn(vigil::fuzz::targets()),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace
