#pragma once
// A hit rate of an evaluation command (classify-eval's benches), with its JSON.
#include <nlohmann/json.hpp>

namespace vigil::cli {

struct Rate {
  int count = 0, hits = 0;
  void add(bool hit) { ++count, hits += hit ? 1 : 0; }
  double rate() const { return count ? static_cast<double>(hits) / count : 0.0; }
  nlohmann::json json() const { return {{"count", count}, {"hits", hits}, {"rate", rate()}}; }
};

}  // namespace vigil::cli
