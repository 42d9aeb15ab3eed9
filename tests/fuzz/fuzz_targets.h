#pragma once
// One entry point per parser of outside input (issue 19). Each takes the bytes a hostile
// file, device or command line could hold and runs them through the same functions the
// workstation and vigil-cli run. A typed refusal (InputError, OutputError, DeviceError and
// their subclasses) is the expected outcome for bad bytes and is swallowed; anything else
// escapes: a crash, a sanitizer report, an untyped exception, or a PropertyViolation when
// a parser accepted the bytes but returned something unusable (NaN, a zones file that does
// not read back). The libFuzzer drivers (fuzz_main.cpp, clang) and the corpus replay test
// (tst_fuzz_corpus.cpp, any compiler) call the same functions.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vigil::fuzz {

using Entry = void (*)(const std::uint8_t* data, std::size_t size);

struct Target {
  const char* name;  // also the corpus folder under tests/fuzz/corpus/
  Entry run;
};

// A parser accepted input but its result breaks its own contract.
class PropertyViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// A station configuration file (hw/station's strict JSON reader), as the workstation loads it.
void stationFile(const std::uint8_t* data, std::size_t size);
void zonesFile(const std::uint8_t* data, std::size_t size);
void pcdCloud(const std::uint8_t* data, std::size_t size);
void plyCloud(const std::uint8_t* data, std::size_t size);
// "fx,fy,cx,cy\n" (vigil-cli planes --intrinsics) followed by the PNG's bytes.
void depthPng(const std::uint8_t* data, std::size_t size);
// An SQLite file given to `incidents verify` (evidence file or incident database).
void evidenceFile(const std::uint8_t* data, std::size_t size);
// Scripted replies of relay boards: product strings, GET_REPORT bytes, transfer lengths and
// failures, driven through listRelayBoards and UsbRelayLights.
void relayReplies(const std::uint8_t* data, std::size_t size);
// First byte: which option (roi, intrinsics, vp, ps-eval lights, light spec, number list);
// the rest: the option's text.
void cliOptions(const std::uint8_t* data, std::size_t size);
// Files of one folder separated by kFileSeparator, in the order the loader's file names are
// listed in fuzz_targets.cpp.
void diligentFolder(const std::uint8_t* data, std::size_t size);
// Light specs (one line), then the light images and the ambient frame, as `normals` loads them.
void photometricSet(const std::uint8_t* data, std::size_t size);

// Text from outside as the screens, the PDF and the terminal show it (vigil/core/display_text.h).
void displayedText(const std::uint8_t* data, std::size_t size);

const std::vector<Target>& targets();

// The separator of the multi-file inputs.
inline constexpr const char* kFileSeparator = "\n--next-file--\n";
std::vector<std::string> splitFiles(const std::uint8_t* data, std::size_t size);
// The files joined as the multi-file targets read them (for the seed maker).
std::string joinFiles(const std::vector<std::string>& files);

// A private temporary folder for this process (created on first use, removed at exit).
const std::string& scratchDir();
void writeFile(const std::string& path, const std::string& bytes);

}  // namespace vigil::fuzz
