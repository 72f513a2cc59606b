// The dense and the adaptive belief side by side over one log: at every update
// the distance between their estimates, and at chosen updates the total-variation
// distance between the beliefs on the fine grid (what the adaptive one
// approximates, measured). Used by `amloc study representations` and its tests.
#ifndef AMLOC_ENGINE_APP_REPRESENTATION_COMPARISON_H_
#define AMLOC_ENGINE_APP_REPRESENTATION_COMPARISON_H_

#include <optional>
#include <vector>

#include "engine/adaptive/adaptive_world.h"
#include "engine/app/localize_run.h"
#include "engine/eval/localization_metrics.h"

namespace amloc {

struct RepresentationStep {
  int step = 0;                           // 1-based update
  double estimate_distance_m = 0;         // between the two estimates
  double heading_difference_deg = 0;      // … and their headings
  std::optional<double> total_variation;  // ½ Σ |dense − adaptive|, at the updates asked for
  bool tiled = false;                     // the adaptive belief was on its tiles
};

struct RepresentationComparison {
  std::vector<RepresentationStep> steps;
  LocalizationMetrics dense, adaptive;             // against the log's truth, where it has one
  double dense_seconds = 0, adaptive_seconds = 0;  // filter time over the log
  CoarseLevel level;                               // the adaptive belief's coarse level
  int handoffs = 0, respreads = 0;
  std::size_t peak_tiles = 0;
};

// Runs options.world's dense and adaptive filters over the scans of
// options.input (recovery as options.recovery; no outputs written) and compares
// them; the total variation is taken at the updates in `tv_steps` and at the last.
Result<RepresentationComparison> CompareRepresentations(const LocalizeOptions& options,
                                                        const std::vector<int>& tv_steps);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_REPRESENTATION_COMPARISON_H_
