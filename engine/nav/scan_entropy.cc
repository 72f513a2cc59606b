#include "engine/nav/scan_entropy.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>

#include "engine/backend/cpu_backend.h"
#include "engine/common/stopwatch.h"

namespace amloc {
namespace {

double Entropy3(const Eigen::Matrix3d& covariance, double log_cell_volume) {
  const double det = covariance.determinant();
  if (!(det > 0)) return 0;
  const double h = 0.5 * std::log(std::pow(2 * kPi * std::exp(1.0), 3) * det) - log_cell_volume;
  return std::max(0.0, h);
}

}  // namespace

MixtureScanEntropy::MixtureScanEntropy(const std::vector<GaussianComponent>& mixture,
                                       const SensorModel& model, const GridMap& grid_map,
                                       const OccupancyField& field, const OdometryNoise& noise,
                                       const ScanEntropyParams& params)
    : model_(model),
      grid_map_(grid_map),
      field_(field),
      noise_(noise),
      params_(params),
      mixture_(mixture),
      points_(MixturePoses(mixture, params.unscented)) {
  if (params.scan_information == ScanInformation::kMap) map_information_.emplace(model, grid_map);
  const double xy = 1.0 / (params.scan_sigma_xy * params.scan_sigma_xy);
  fixed_information_ =
      Eigen::Vector3d(xy, xy, 1.0 / (params.scan_sigma_theta * params.scan_sigma_theta))
          .asDiagonal();
  const LikelihoodTable& m = model.likelihood;
  num_bins_ = m.num_bins();
  // Quantile tables: s = F_d^-1((q + 0.5) / 256).
  quantile_.assign(static_cast<std::size_t>(num_bins_) * 256, 0);
  for (int d = 0; d < num_bins_; ++d) {
    double acc = 0;
    int s = 0;
    for (int q = 0; q < 256; ++q) {
      const double u = (q + 0.5) / 256.0;
      while (s < num_bins_ - 1 && acc + m.Probability(s, d) < u) {
        acc += m.Probability(s, d);
        ++s;
      }
      quantile_[static_cast<std::size_t>(d) * 256 + q] =
          static_cast<std::uint8_t>(std::min(s, 255));
    }
  }
  // Stratified uniforms per stop, point, scan and beam, fixed for every target.
  const int beams = static_cast<int>(model.rig.beams.size());
  const int r = std::max(1, params.scans_per_point);
  draws_.resize(kMaxScanStops * points_.size() * static_cast<std::size_t>(r) * beams);
  std::mt19937_64 engine(0x9E3779B97F4A7C15ull);
  std::vector<int> strata(static_cast<std::size_t>(r));
  for (std::size_t i = 0; i < kMaxScanStops * points_.size(); ++i) {
    for (int k = 0; k < beams; ++k) {
      for (int j = 0; j < r; ++j) strata[static_cast<std::size_t>(j)] = j;
      for (int j = r - 1; j > 0; --j) {  // Fisher-Yates with the engine's raw output
        std::swap(strata[static_cast<std::size_t>(j)],
                  strata[engine() % static_cast<std::uint64_t>(j + 1)]);
      }
      for (int j = 0; j < r; ++j) {
        const double u = (strata[static_cast<std::size_t>(j)] +
                          static_cast<double>(engine() >> 11) * 0x1.0p-53) /
                         r;
        draws_[(i * r + j) * beams + k] =
            static_cast<std::uint8_t>(std::min(255.0, std::floor(u * 256)));
      }
    }
  }
  const GridGeometry& g = grid_map.geometry;
  log_cell_volume_ = std::log(g.xy_res() * g.xy_res() * g.theta_res());
  double h = 0;
  for (std::size_t c = 0; c < mixture_.size(); ++c) {
    const double w = mixture_[c].weight;
    if (w > 0) {
      h += -w * std::log(w) + w * ComponentEntropy(static_cast<int>(c), 0, 0, nullptr);
    }
  }
  prior_entropy_ = h;
}

Eigen::Matrix3d MixtureScanEntropy::MovedCovariance(int c, double distance, double turn) const {
  const GaussianComponent& comp = mixture_[static_cast<std::size_t>(c)];
  Eigen::Matrix3d sigma = comp.covariance;
  if (distance > 0 || turn != 0) {
    // Linearised move by `distance` along the heading θ + turn: the heading's
    // uncertainty swings the arrival point, and odometry noise adds its own.
    const double psi = comp.mean.z() + turn;
    Eigen::Matrix3d j = Eigen::Matrix3d::Identity();
    j(0, 2) = -distance * std::sin(psi);
    j(1, 2) = distance * std::cos(psi);
    const double st = noise_.trans_per_trans * distance + noise_.trans_per_rot * std::fabs(turn) +
                      noise_.min_xy_sigma;
    const double sr = noise_.rot_per_rot * std::fabs(turn) + noise_.rot_per_trans * distance +
                      noise_.min_theta_sigma;
    sigma = j * sigma * j.transpose();
    sigma(0, 0) += st * st;
    sigma(1, 1) += st * st;
    sigma(2, 2) += sr * sr;
  }
  return sigma;
}

Eigen::Matrix3d MixtureScanEntropy::MovedInformation(int c, double ahead, double left) const {
  const GaussianComponent& comp = mixture_[static_cast<std::size_t>(c)];
  const double distance = std::hypot(ahead, left);
  const double turn = distance > 0 ? std::atan2(left, ahead) : 0.0;
  const WeightedPose mean{comp.mean.x(), comp.mean.y(), comp.mean.z(), 1.0, 0};
  GaussianComponent arrived;
  arrived.weight = 1;
  double x, y;
  TargetPoint(mean, ahead, left, &x, &y);
  arrived.mean = Eigen::Vector3d(x, y, comp.mean.z() + turn);
  arrived.covariance = MovedCovariance(c, distance, turn);
  const GridGeometry& g = grid_map_.geometry;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  double free_weight = 0;
  for (const WeightedPose& p : MixturePoses({arrived}, /*unscented=*/true)) {
    const int ix = g.ColumnOf(p.x), iy = g.RowOf(p.y);
    if (ix < 0 || iy < 0 || !grid_map_.IsFree(ix, iy)) continue;
    information += p.weight * map_information_->AtCell(g.BinOf(p.theta), iy, ix);
    free_weight += p.weight;
  }
  return free_weight > 0 ? Eigen::Matrix3d(information / free_weight) : information;
}

double MixtureScanEntropy::ComponentEntropy(int c, double distance, double turn,
                                            const Eigen::Matrix3d* scan_information) const {
  Eigen::Matrix3d sigma = MovedCovariance(c, distance, turn);
  if (scan_information) sigma = (sigma.inverse() + *scan_information).inverse();
  return Entropy3(sigma, log_cell_volume_);
}

double MixtureScanEntropy::EvaluateParts(double ahead, double left, double* between_out,
                                         double* within_out) const {
  const std::size_t m = mixture_.size();
  std::vector<double> component_weight(m, 0.0);
  const double between = Between({ScanStop{ahead, left}}, &component_weight);
  if (std::isnan(between)) return between;
  const double distance = std::hypot(ahead, left);
  const double turn = distance > 0 ? std::atan2(left, ahead) : 0.0;
  double within = 0;
  for (std::size_t c = 0; c < m; ++c) {
    if (!(component_weight[c] > 0)) continue;
    if (!params_.within_after_move) {
      within += component_weight[c] * ComponentEntropy(static_cast<int>(c), 0, 0, nullptr);
      continue;
    }
    const Eigen::Matrix3d scan_information =
        map_information_ ? MovedInformation(static_cast<int>(c), ahead, left) : fixed_information_;
    within += component_weight[c] *
              ComponentEntropy(static_cast<int>(c), distance, turn, &scan_information);
  }
  if (between_out) *between_out = between;
  if (within_out) *within_out = within;
  return between + within;
}

double MixtureScanEntropy::Between(const std::vector<ScanStop>& stops,
                                   std::vector<double>* component_weight) const {
  const GridGeometry& g = grid_map_.geometry;
  const RangeTableSet& tables = *model_.tables;
  const int beams = static_cast<int>(model_.rig.beams.size());
  const std::size_t n = points_.size();
  const int num_stops = std::min(static_cast<int>(stops.size()), kMaxScanStops);
  const std::size_t per_stop = n * static_cast<std::size_t>(beams);
  std::vector<double> weight(n, 0.0);
  // bins[s · per_stop + j · beams + k]: beam k's expected bin for point j at stop s.
  std::vector<int> bins(num_stops * per_stop, 0);
  double total = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const WeightedPose& p = points_[j];
    double w = p.weight;
    double from_ahead = 0, from_left = 0, heading = 0;
    for (int s = 0; s < num_stops && w > 0; ++s) {
      const ScanStop& stop = stops[static_cast<std::size_t>(s)];
      // The robot turns toward the stop, then drives there (standing keeps the heading).
      if (stop.ahead != from_ahead || stop.left != from_left) {
        heading = std::atan2(stop.left - from_left, stop.ahead - from_ahead);
      }
      from_ahead = stop.ahead;
      from_left = stop.left;
      double x, y;
      TargetPoint(p, stop.ahead, stop.left, &x, &y);
      const int ix = g.ColumnOf(x), iy = g.RowOf(y);
      if (ix < 0 || iy < 0 || !grid_map_.IsFree(ix, iy)) {
        w = 0;
        break;
      }
      w *= 1.0 - field_.At(x, y);
      const int it = g.BinOf(p.theta + heading);
      int* b = &bins[s * per_stop + j * beams];
      for (int k = 0; k < beams; ++k) b[k] = tables.ExpectedBin(k, it, iy, ix);
    }
    if (!(w > 0)) continue;
    weight[j] = w;
    total += w;
  }
  if (!(total > 1e-12)) return std::nan("");
  for (std::size_t j = 0; j < n; ++j) {
    weight[j] /= total;
    if (component_weight) {
      (*component_weight)[static_cast<std::size_t>(points_[j].component)] += weight[j];
    }
  }
  // The expected entropy of the posterior over components after the scans drawn
  // from each point.
  const std::size_t m = mixture_.size();
  const int r = std::max(1, params_.scans_per_point);
  double between = 0;
  std::vector<double> log_post(n), post_c(m);
  std::vector<int> reading(num_stops * static_cast<std::size_t>(beams));
  for (std::size_t i = 0; i < n; ++i) {
    if (weight[i] == 0) continue;
    double h_i = 0;
    for (int draw = 0; draw < r; ++draw) {
      for (int s = 0; s < num_stops; ++s) {
        const std::uint8_t* u = &draws_[((s * n + i) * r + draw) * beams];
        const int* b = &bins[s * per_stop + i * beams];
        for (int k = 0; k < beams; ++k) {
          reading[s * beams + k] = quantile_[static_cast<std::size_t>(b[k]) * 256 + u[k]];
        }
      }
      double best = -1e300;
      for (std::size_t j = 0; j < n; ++j) {
        if (weight[j] == 0) continue;
        double l = std::log(weight[j]);
        for (int s = 0; s < num_stops; ++s) {
          const int* bj = &bins[s * per_stop + j * beams];
          const int* sk = &reading[s * beams];
          for (int k = 0; k < beams; ++k) l += model_.likelihood.LogRow(sk[k])[bj[k]];
        }
        log_post[j] = l;
        best = std::max(best, l);
      }
      std::fill(post_c.begin(), post_c.end(), 0.0);
      double z = 0;
      for (std::size_t j = 0; j < n; ++j) {
        if (weight[j] == 0) continue;
        const double p = std::exp(log_post[j] - best);
        post_c[static_cast<std::size_t>(points_[j].component)] += p;
        z += p;
      }
      for (double p : post_c) {
        if (p > 0) h_i -= (p / z) * std::log(p / z);
      }
    }
    between += weight[i] * h_i / r;
  }
  return between;
}

SampledScanEntropy SampleScanEntropy(const Belief& belief, const GridMap& grid_map,
                                     std::shared_ptr<const SensorModel> model,
                                     const OdometryNoise& noise, double ahead, double left,
                                     int samples, std::uint64_t seed, int threads) {
  const Stopwatch stopwatch;
  SampledScanEntropy result;
  const GridGeometry& g = belief.geometry();
  CpuBackend backend(model->tables, grid_map.free, threads);
  backend.SetBelief(belief);
  const double distance = std::hypot(ahead, left);
  const OdometryIncrement increment{distance > 0 ? std::atan2(left, ahead) : 0.0, distance, 0.0};
  const MotionPlan plan = PlanMotion(increment, noise, g);
  if (!plan.identity) backend.ApplyMotion(plan);
  const Belief moved = backend.GetBelief();
  // Cumulative mass over the real cells, in index order.
  std::vector<double> cumulative;
  std::vector<std::size_t> cell_index;
  double sum = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      const float* row = moved.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (row[ix] <= 0) continue;
        sum += row[ix];
        cumulative.push_back(sum);
        cell_index.push_back(g.Index(it, iy, ix));
      }
    }
  }
  if (cumulative.empty() || samples <= 0) return result;
  std::mt19937_64 engine(seed);
  const auto uniform = [&engine]() { return static_cast<double>(engine() >> 11) * 0x1.0p-53; };
  const LikelihoodTable& m = model->likelihood;
  const int num_bins = m.num_bins();
  const RangeTableSet& tables = *model->tables;
  const int beams = static_cast<int>(model->rig.beams.size());
  double total = 0, total2 = 0;
  for (int n = 0; n < samples; ++n) {
    const double u = uniform() * sum;
    const std::size_t pick = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u) -
                                 cumulative.begin()),
        cumulative.size() - 1);
    const std::size_t index = cell_index[pick];
    const int it = static_cast<int>(index / g.slice_stride());
    const int iy = static_cast<int>((index % g.slice_stride()) / g.row_stride());
    const int ix = static_cast<int>(index % g.row_stride());
    std::vector<BeamLikelihood> likelihoods;
    for (int k = 0; k < beams; ++k) {
      const int d = tables.ExpectedBin(k, it, iy, ix);
      double v = uniform(), acc = 0;
      int s = num_bins - 1;
      for (int b = 0; b < num_bins; ++b) {
        acc += m.Probability(b, d);
        if (v < acc) {
          s = b;
          break;
        }
      }
      likelihoods.push_back(
          BeamLikelihood{tables.beam_table[k], tables.beam_offset[k], m.LogRow(s)});
    }
    backend.SetBelief(moved);
    backend.ApplyBeams(likelihoods);
    const double h = backend.Entropy();
    total += h;
    total2 += h * h;
  }
  result.samples = samples;
  result.mean = total / samples;
  const double var =
      samples > 1 ? std::max(0.0, (total2 - samples * result.mean * result.mean) / (samples - 1))
                  : 0.0;
  result.standard_error = std::sqrt(var / samples);
  result.time_ms = stopwatch.Milliseconds();
  return result;
}

}  // namespace amloc
