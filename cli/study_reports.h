// What the studies print on stdout once their outputs are written, by the study
// commands and by `amloc merge`.
#ifndef AMLOC_CLI_STUDY_REPORTS_H_
#define AMLOC_CLI_STUDY_REPORTS_H_

#include <cstdio>
#include <optional>

#include "engine/app/kidnap_assembly.h"
#include "engine/app/resolution_study.h"

namespace amloc::cli {

// Prints `value` in `format`, or a dash when it is absent.
template <typename T>
void PrintOptional(const char* format, const std::optional<T>& value) {
  if (!value) {
    std::printf("%8s", "-");
  } else {
    std::printf(format, static_cast<double>(*value));
  }
}

// Prints a row per grid (size, memory, time, accuracy; refusals with their
// reason) and the log–log slopes of time against cells.
void PrintResolutionTable(const ResolutionStudyResult& result);

// Prints a line per recovery share: the error before the kidnap, whether and when
// the estimate came back within the tolerance, the final error and the time.
void PrintKidnapRuns(const KidnapStudyResult& result);

}  // namespace amloc::cli

#endif  // AMLOC_CLI_STUDY_REPORTS_H_
