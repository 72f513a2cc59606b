// What the experiments print on stdout once their outputs are written, by the
// experiment commands and by `amloc merge`.
#ifndef AMLOC_CLI_EXPERIMENT_REPORTS_H_
#define AMLOC_CLI_EXPERIMENT_REPORTS_H_

#include <map>
#include <string>

#include "engine/app/navigation_assembly.h"
#include "engine/app/sensing_assembly.h"

namespace amloc::cli {

// Prints each policy's entropy and L1 errors after `steps` readings, mean over `runs`.
void PrintSensingCurves(const SensingExperimentResult& result, int steps, int runs);

// Prints each navigation policy's runs, successes and median time and distance,
// then every pair's comparison from the same starts.
void PrintNavigationTallies(const NavigationTallies& tallies);

}  // namespace amloc::cli

#endif  // AMLOC_CLI_EXPERIMENT_REPORTS_H_
