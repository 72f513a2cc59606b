// The readers of a backend's belief, for the tests that a motion's pending
// renormalisation reaches each of them (the CPU and the Vulkan backend).
#ifndef AMLOC_TESTS_SUPPORT_BELIEF_READERS_H_
#define AMLOC_TESTS_SUPPORT_BELIEF_READERS_H_

#include <vector>

#include "engine/backend/filter_backend.h"
#include "engine/backend/motion_plan.h"

namespace amloc::test {

// What the readers read with: the scan, the histograms' table and offsets, the
// exhaustive sum's likelihood and a second motion.
struct ReaderInputs {
  std::vector<BeamLikelihood> beams;
  const RangeTable* table = nullptr;
  std::vector<int> offsets;
  int num_bins = 0;
  std::vector<double> likelihood;  // [s · num_bins + d]
  int exhaustive_offset = 0;
  MotionPlan motion;
};

// The number of readers ReadThenScan knows.
inline constexpr int kBeliefReaders = 9;

// Returns what reader `reader` (0 … kBeliefReaders − 1: entropy, mass, Normalize,
// the peak's value, a scan, MixUniform, histograms, exhaustive sum, a motion)
// returns on `backend`, then what a scan of `in.beams` and the entropy after it
// return.
std::vector<double> ReadThenScan(ComputeBackend& backend, int reader, const ReaderInputs& in);

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SUPPORT_BELIEF_READERS_H_
