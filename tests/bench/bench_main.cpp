// Shared main of Vigil's benchmarks: one thread (OpenCV too), medians over repetitions, and
// the speed-up of every BM_X over its BM_X_Baseline measured in the same run.
#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      // Pair "BM_X/args" with "BM_X_Baseline/args" whatever their iteration settings.
      std::string name = run.run_name.str();
      const std::string::size_type it = name.find("/iterations:");
      if (it != std::string::npos) name.erase(it);
      medians_[name] = run.GetAdjustedRealTime();
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nSpeed-up over the baseline in this run (median real time):\n");
    for (const auto& [name, time] : medians_) {
      const std::string::size_type at = name.find("_Baseline");
      if (at == std::string::npos) continue;
      const std::string fast = name.substr(0, at) + name.substr(at + 9);
      const auto it = medians_.find(fast);
      if (it == medians_.end() || it->second <= 0.0) continue;
      std::printf("  %-48s %8.1fx  (%.3g vs %.3g %s)\n", fast.c_str(), time / it->second,
                  it->second, time, "per iteration, time unit as above");
    }
  }

 private:
  std::map<std::string, double> medians_;
};

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  std::vector<char*> args(argv, argv + argc);
  std::string reps = "--benchmark_repetitions=5";
  std::string aggregates = "--benchmark_report_aggregates_only=true";
  bool hasReps = false;
  for (int i = 1; i < argc; ++i) hasReps = hasReps || std::string(argv[i]).rfind("--benchmark_repetitions", 0) == 0;
  if (!hasReps) {
    args.push_back(reps.data());
    args.push_back(aggregates.data());
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
