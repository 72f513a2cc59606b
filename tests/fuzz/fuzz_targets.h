// The fuzz targets of every parser amloc feeds with other people's bytes: map
// YAML + image, images alone, the Wean map, CARMEN and Wean log lines, whole log
// files, .npy arrays, beliefs with their sidecar, and the live driver's command
// lines. Each takes one input and returns 0; it aborts (so libFuzzer and the
// regression test report it) when a parser breaks a promise: an error that does
// not name its file, line or field, or a value that contradicts its own shape.
// The same functions run under libFuzzer (tests/fuzz, AMLOC_BUILD_FUZZERS) and
// over the stored corpus and regressions in the normal suite (tests/bad_inputs).
#ifndef AMLOC_TESTS_FUZZ_FUZZ_TARGETS_H_
#define AMLOC_TESTS_FUZZ_FUZZ_TARGETS_H_

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace amloc::fuzz {

// Separates the two files of a two-file input (YAML | image, JSON sidecar | npy).
inline constexpr std::string_view kSplit = "\n@@@@\n";

// YAML description, kSplit, image bytes (written as `map.img`) → LoadRosMap.
int FuzzMapYaml(const std::uint8_t* data, std::size_t size);
// PGM or PNG bytes → ReadImage.
int FuzzImage(const std::uint8_t* data, std::size_t size);
// A Wean Hall .dat map (plain or gzip) → LoadWeanMap.
int FuzzWeanMap(const std::uint8_t* data, std::size_t size);
// Text lines → ParseLogLine as CARMEN (also the live link's data lines).
int FuzzCarmenLine(const std::uint8_t* data, std::size_t size);
// Text lines → ParseLogLine as Wean.
int FuzzWeanLine(const std::uint8_t* data, std::size_t size);
// A whole log file (plain or gzip, format detected) → LogReader and ScanAssembler.
int FuzzLogFile(const std::uint8_t* data, std::size_t size);
// .npy bytes → ParseNpyHeader and ReadNpy{Float32,Uint8,Uint16}.
int FuzzNpy(const std::uint8_t* data, std::size_t size);
// JSON sidecar, kSplit, .npy bytes → LoadBelief.
int FuzzBelief(const std::uint8_t* data, std::size_t size);
// Command lines a localizer sends a robot driver → ParseRobotCommand, applied to
// a small simulated robot that then steps.
int FuzzRobotCommand(const std::uint8_t* data, std::size_t size);

struct FuzzTarget {
  const char* name;  // also the folder of its corpus and regressions
  int (*run)(const std::uint8_t* data, std::size_t size);
};

// Returns every target, by name.
const std::vector<FuzzTarget>& AllFuzzTargets();

}  // namespace amloc::fuzz

#endif  // AMLOC_TESTS_FUZZ_FUZZ_TARGETS_H_
