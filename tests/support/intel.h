// The real Intel Research Lab data the end-to-end tests run on: its map
// (maps/intel) and the first 60 scans of its log (tests/data/intel_head.log.gz).
#ifndef AMLOC_TESTS_SUPPORT_INTEL_H_
#define AMLOC_TESTS_SUPPORT_INTEL_H_

#include <string>

#include "engine/app/localize_run.h"
#include "tests/support/temp_dir.h"

namespace amloc::test {

// Returns the path of the Intel map's YAML.
std::string IntelMapPath();

// Returns the path of the head of the Intel log (gzip).
std::string IntelLogPath();

// Returns options to localize `log` on the Intel map with 24 laser beams on a
// grid of `xy_res` metres and `angles` headings; no outputs are written.
LocalizeOptions IntelLaserOptions(const std::string& log, double xy_res, int angles);

// Sets the poses CSV and the summary JSON of `options` to poses.csv and summary.json in `dir`.
void WriteOutputsIn(const TempDir& dir, LocalizeOptions* options);

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SUPPORT_INTEL_H_
