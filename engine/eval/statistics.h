// Statistics the studies report: log–log slopes of cost against grid size, and
// mean ± spread curves over repeated runs.
#ifndef AMLOC_ENGINE_EVAL_STATISTICS_H_
#define AMLOC_ENGINE_EVAL_STATISTICS_H_

#include <optional>
#include <vector>

namespace amloc {

// Returns the least-squares slope of log y against log x over the points where
// both are finite and positive; nullopt with fewer than two distinct x.
std::optional<double> LogLogSlope(const std::vector<double>& x, const std::vector<double>& y);

// Mean and (population) standard deviation per index over runs; NaN where no run
// has a finite value there.
struct MeanCurve {
  std::vector<double> mean, stddev;
  std::vector<int> count;  // runs with a finite value at each index
};

// Returns the curve of the first `length` entries of `runs`, skipping NaN entries.
MeanCurve MeanOverRuns(const std::vector<std::vector<double>>& runs, int length);

}  // namespace amloc

#endif  // AMLOC_ENGINE_EVAL_STATISTICS_H_
