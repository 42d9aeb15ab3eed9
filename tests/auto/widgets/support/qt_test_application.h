#pragma once
// The QApplication of a GoogleTest binary (the shared test main creates none). Call
// ensureApplication() in a fixture's SetUpTestSuite() or at the start of a test; the
// application lives until the process exits. Tests run on the offscreen platform
// (QT_QPA_PLATFORM=offscreen, set by vigil_add_test ... QT) with a fixed font and style so
// that pixels come out the same everywhere.

class QApplication;

namespace vigil::test {

QApplication& ensureApplication();

// Runs the event loop until `condition` holds or `timeoutMs` passes; returns the condition.
template <typename Condition>
bool waitUntil(Condition condition, int timeoutMs = 5000);

void processEventsFor(int ms);
bool processEventsUntil(bool (*condition)(void*), void* context, int timeoutMs);

template <typename Condition>
bool waitUntil(Condition condition, int timeoutMs) {
  return processEventsUntil([](void* c) { return (*static_cast<Condition*>(c))(); }, &condition,
                            timeoutMs);
}

}  // namespace vigil::test
