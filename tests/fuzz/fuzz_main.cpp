// The libFuzzer driver of one target (clang, -fsanitize=fuzzer): VIGIL_FUZZ_ENTRY names the
// entry point of fuzz_targets.h. Anything that escapes it is a finding.
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vigil::fuzz::VIGIL_FUZZ_ENTRY(data, size);
  return 0;
}
