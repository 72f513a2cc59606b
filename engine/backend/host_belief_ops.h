// The expected-entropy and recovery operations as plain loops over a belief on
// the host: the reference backend's implementation, and the path a device
// backend takes for an operation it has no kernel for.
#ifndef AMLOC_ENGINE_BACKEND_HOST_BELIEF_OPS_H_
#define AMLOC_ENGINE_BACKEND_HOST_BELIEF_OPS_H_

#include <cstdint>
#include <vector>

#include "engine/grid/belief.h"
#include "engine/sensor/range_table.h"

namespace amloc {

// Returns EntropyBackend::RangeHistograms for `belief` by plain loops, one offset at a time.
std::vector<std::vector<double>> HostRangeHistograms(const Belief& belief, const RangeTable& table,
                                                     const std::vector<int>& offsets,
                                                     int num_bins);

// Returns EntropyBackend::ExhaustiveExpectedEntropy for `belief` by plain loops.
double HostExhaustiveExpectedEntropy(const Belief& belief, const RangeTable& table, int offset,
                                     const std::vector<double>& likelihood, int num_bins);

// Applies FilterBackend::MixUniform to `belief` in place, with the free cells of
// `free_mask` ([y][x], the geometry's row stride, 1 = free); returns the mass
// before renormalising (1 when nothing changed).
double HostMixUniform(Belief& belief, double epsilon, const std::uint8_t* free_mask);

}  // namespace amloc

#endif  // AMLOC_ENGINE_BACKEND_HOST_BELIEF_OPS_H_
