// Helpers shared by the expected-entropy tests: a small room with real sensor
// models on it (the B21 sonar ring, a laser rig taken from a scan), and beliefs of
// the shapes the methods are checked on (random dense, sparse, Gaussian blobs).
#ifndef AMLOC_TESTS_ENTROPY_ENTROPY_TEST_UTIL_H_
#define AMLOC_TESTS_ENTROPY_ENTROPY_TEST_UTIL_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/filter/markov_filter.h"
#include "engine/grid/belief.h"
#include "engine/map/grid_map.h"

namespace amloc::test {

// A 3.0 m × 2.0 m room (5 cm pixels) with a box, a slanted wall and an unknown
// patch, as a grid at `xy_res` with `ntheta` headings.
std::shared_ptr<const GridMap> SmallRoom(double xy_res, int ntheta);

// The B21 sonar ring (24 sonars, 6.5 m, 0.1 m bins: 66 bins, uint8 tables) on `grid_map`.
std::shared_ptr<const SensorModel> SonarModel(const GridMap& grid_map);

// 24 beams of a 180-beam laser scan from −90° (8 m, 0.1 m bins: 81 bins, uint8
// tables) on `grid_map`.
std::shared_ptr<const SensorModel> LaserModel(const GridMap& grid_map);

// Returns a normalised belief with random values on about `fraction` of the free
// cells and zero elsewhere; with `empty_slices`, every third heading holds nothing.
Belief SparseBelief(const GridMap& grid_map, double fraction, bool empty_slices,
                    std::uint32_t seed);

// One Gaussian blob of a belief: centre (grid frame, metres and radians), spread
// and share of the mass.
struct Blob {
  double x, y, theta;
  double sigma_xy, sigma_theta;
  double weight;
};

// Returns the normalised belief Σ_j weight_j N(centre_j, σ_j) on the free cells
// (each blob normalised over the grid before weighting).
Belief BlobBelief(const GridMap& grid_map, const std::vector<Blob>& blobs);

// Returns the uniform belief on the free cells.
Belief Uniform(const GridMap& grid_map);

}  // namespace amloc::test

#endif  // AMLOC_TESTS_ENTROPY_ENTROPY_TEST_UTIL_H_
