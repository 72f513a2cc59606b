// E_a[H]: the expected entropy of the belief after moving to a target point a
// (ahead, left) and taking a full scan of every sensor of the rig (paper eqs. 4–6
// with the sensation the joint of all beams). Two estimators:
//
// * `mixture` (fast, used for decisions). The belief is the Gaussian mixture of
//   FitGaussianMixture; each component c is stood for by points l_j (its mean, or
//   its unscented points) carrying its weight w_j. Moving to a: each point is
//   carried to f_a(l_j) with heading θ_j + atan2(left, ahead) (rotate toward a,
//   drive there), and keeps weight w_j·(1 − P_occ(f_a(l_j))) — the motion update
//   removes mass that would land on an obstacle. The expected readings are looked
//   up in the range tables, d_jk = D_k(f_a(l_j)). For each point i, R scans are
//   drawn from P(s | l_i) (all beams; stratified draws s_k = F_{d_ik}⁻¹(u) with
//   the same uniforms u for every target, so E_a[H] is smooth in a), and each
//   scan's posterior over the points p(j | s) ∝ w_j Π_k M[s_k][d_jk] is summed
//   into components; H_i is the mean over the R scans of its entropy, and
//   E_a[H] ≈ Σ_i w_i H_i + Σ_c w'_c H_c (w'_c the arriving weights), where H_c is
//   the entropy on the grid of component c's Gaussian, ½ ln((2πe)³ det Σ) −
//   ln(cell volume), at least 0, with the covariance after the move (linearised,
//   plus odometry noise) and the scan (plus the scan information: fixed,
//   diag(σ_xy⁻², σ_xy⁻², σ_θ⁻²), or from the map: MapScanInformation averaged
//   over the 7 points (mean, ±2 Cholesky columns) of the component's Gaussian
//   after the move that lie in free cells, the cells its posterior can take:
//   the expected Fisher information of the Van Trees bound); without
//   `within_after_move`, its covariance now.
//   O(R·m²·beams) per target for m points.
// * `sampled` (the validation reference): Bel_a by the filter's own motion update
//   of the full grid (a CPU backend copy); then, n times, l ~ Bel_a, s_k ~ P(s | l)
//   for every beam, Bel_{a,s} by the full sensor update, H(Bel_{a,s}); the mean and
//   its standard error. O(n·|L|·beams).
#ifndef AMLOC_ENGINE_NAV_SCAN_ENTROPY_H_
#define AMLOC_ENGINE_NAV_SCAN_ENTROPY_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/common/enum_names.h"
#include "engine/filter/markov_filter.h"
#include "engine/filter/motion_model.h"
#include "engine/nav/occupancy.h"
#include "engine/nav/scan_information.h"

namespace amloc {

// What the within-component term takes a full scan to tell about the pose.
enum class ScanInformation {
  kFixed,  // diag(σ_xy⁻², σ_xy⁻², σ_θ⁻²) everywhere
  kMap,    // MapScanInformation averaged over the component after the move
};

inline constexpr EnumName<ScanInformation> kScanInformationNames[] = {
    {ScanInformation::kFixed, "fixed"}, {ScanInformation::kMap, "map"}};

struct ScanEntropyParams {
  bool unscented = false;         // 7 points per component instead of the mean alone
  int scans_per_point = 8;        // R: scans drawn per point
  bool within_after_move = true;  // see above
  // What one full scan pins down: calibrated against the sampled reference
  // (docs/evaluation.md §7). 0.1 m and 3° overestimated E_a[H] by about 2 nats.
  double scan_sigma_xy = 0.05;                      // metres
  double scan_sigma_theta = DegreesToRadians(2.0);  // radians
  ScanInformation scan_information = ScanInformation::kFixed;
};

// A stop of a planned sequence of scans: a target point in the robot frame now.
struct ScanStop {
  double ahead = 0, left = 0;  // metres
};

// The most stops MixtureScanEntropy::BetweenAfterScans takes.
inline constexpr int kMaxScanStops = 2;

// The mixture estimator, prepared once per belief: the points, the KL table and
// the components' covariances.
class MixtureScanEntropy {
 public:
  // Prepares the estimator for `mixture` over `model`'s tables, with the field
  // for the occupancy of arrival points and `noise` for the motion's spread.
  MixtureScanEntropy(const std::vector<GaussianComponent>& mixture, const SensorModel& model,
                     const GridMap& grid_map, const OccupancyField& field,
                     const OdometryNoise& noise, const ScanEntropyParams& params);

  // Returns E_a[H] for the target (ahead, left) in nats; NaN when no point of
  // the mixture can arrive there (every one lands on an obstacle). Thread-safe.
  double Evaluate(double ahead, double left) const {
    return EvaluateParts(ahead, left, nullptr, nullptr);
  }
  // As Evaluate, also returning the two terms: the expected entropy over
  // components (`between`) and the components' own (`within`); either may be null.
  double EvaluateParts(double ahead, double left, double* between, double* within) const;
  // Returns the expected entropy over components after a scan at each of `stops`
  // in turn (at most kMaxScanStops), the robot turning toward each and driving
  // straight to it; NaN when no point of the mixture can arrive at every stop.
  // One stop gives EvaluateParts' `between` to the bit. Thread-safe.
  double BetweenAfterScans(const std::vector<ScanStop>& stops) const {
    return Between(stops, nullptr);
  }
  // Returns the mixture's own entropy estimate now (no move, no scan).
  double PriorEntropy() const { return prior_entropy_; }

 private:
  // BetweenAfterScans, also adding each component's share of the arriving
  // weight into `component_weight` (sized to the mixture) unless it is null.
  double Between(const std::vector<ScanStop>& stops, std::vector<double>* component_weight) const;
  // Returns component c's covariance after moving by `distance` with `turn`.
  Eigen::Matrix3d MovedCovariance(int c, double distance, double turn) const;
  // Returns the map's scan information averaged over component c's Gaussian
  // after the move to (ahead, left), over its points in free cells.
  Eigen::Matrix3d MovedInformation(int c, double ahead, double left) const;
  // Returns H_c after moving by `distance` with `turn`, and after a scan of
  // `scan_information` unless it is null.
  double ComponentEntropy(int c, double distance, double turn,
                          const Eigen::Matrix3d* scan_information) const;

  const SensorModel& model_;
  const GridMap& grid_map_;
  const OccupancyField& field_;
  OdometryNoise noise_;
  ScanEntropyParams params_;
  std::optional<MapScanInformation> map_information_;  // for ScanInformation::kMap
  Eigen::Matrix3d fixed_information_;                  // diag(σ_xy⁻², σ_xy⁻², σ_θ⁻²)
  std::vector<GaussianComponent> mixture_;
  std::vector<WeightedPose> points_;
  int num_bins_ = 0;
  std::vector<std::uint8_t> quantile_;  // per d: 256 quantiles of P(s | d) (bins < 256)
  std::vector<std::uint8_t> draws_;     // per stop, point, scan, beam: the uniform's byte
  double log_cell_volume_ = 0;
  double prior_entropy_ = 0;
};

// The sampled full-grid estimate of E_a[H].
struct SampledScanEntropy {
  double mean = 0;
  double standard_error = 0;
  int samples = 0;
  double time_ms = 0;
};

// Returns the sampled estimate for the target (ahead, left) from `belief`, with
// `samples` draws from a generator seeded by `seed`, on a CPU backend with
// `threads` threads (0 = all cores).
SampledScanEntropy SampleScanEntropy(const Belief& belief, const GridMap& grid_map,
                                     std::shared_ptr<const SensorModel> model,
                                     const OdometryNoise& noise, double ahead, double left,
                                     int samples, std::uint64_t seed, int threads);

}  // namespace amloc

#endif  // AMLOC_ENGINE_NAV_SCAN_ENTROPY_H_
