#include "vigil/core/parallel_tasks.h"

#include <exception>
#include <opencv2/core.hpp>
#include <vector>

namespace vigil {

void runTasks(int count, const std::function<void(int)>& task) {
  if (count <= 0) return;
  std::vector<std::exception_ptr> failed(static_cast<size_t>(count));
  cv::parallel_for_(cv::Range(0, count), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) {
      try {
        task(k);
      } catch (...) {
        failed[static_cast<size_t>(k)] = std::current_exception();
      }
    }
  }, count);
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
}

}  // namespace vigil
