#pragma once
// Independent pieces of one piece of engine work, run at once on OpenCV's thread pool (the
// work is too small for each piece to be split on its own: a rectangle's three images, the
// bar search's angles).
#include <functional>

namespace vigil {

// Runs task(0) … task(count - 1), in any order and on any threads, and returns when all have
// ended. The first exception (in task order) is rethrown as it was thrown: OpenCV's own
// loop would turn a typed engine error (InputError, Cancelled) into a cv::Exception.
void runTasks(int count, const std::function<void(int)>& task);

}  // namespace vigil
