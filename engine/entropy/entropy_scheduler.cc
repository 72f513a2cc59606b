#include "engine/entropy/entropy_scheduler.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/common/stopwatch.h"

namespace amloc {
namespace {

int ArgMin(const std::vector<int>& sensors, const std::vector<double>& values) {
  if (values.empty()) return -1;
  return sensors[std::min_element(values.begin(), values.end()) - values.begin()];
}

// Returns E_k[H] for each sensor by the literal double sum.
std::vector<double> ExhaustiveEntropies(ComputeBackend& backend, const SensorModel& model,
                                        const std::vector<int>& sensors) {
  const RangeTableSet& tables = *model.tables;
  const LikelihoodTable& likelihood = model.likelihood;
  std::vector<double> expected;
  for (int k : sensors) {
    expected.push_back(backend.ExhaustiveExpectedEntropy(
        tables.tables[tables.beam_table[k]], tables.beam_offset[k], likelihood.probabilities(),
        likelihood.num_bins()));
  }
  return expected;
}

// Returns E_k[H] = H − I_k for each sensor by the exact method, from the belief's
// mass per expected-range bin; sensors that share a range table (a ring) have
// their histograms built together.
std::vector<double> ExactEntropies(ComputeBackend& backend, const SensorModel& model,
                                   const std::vector<int>& sensors, double prior_entropy) {
  const RangeTableSet& tables = *model.tables;
  const LikelihoodTable& likelihood = model.likelihood;
  std::vector<double> expected(sensors.size(), prior_entropy);
  for (std::size_t t = 0; t < tables.tables.size(); ++t) {
    std::vector<std::size_t> members;
    std::vector<int> offsets;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      if (tables.beam_table[sensors[i]] != static_cast<int>(t)) continue;
      members.push_back(i);
      offsets.push_back(tables.beam_offset[sensors[i]]);
    }
    if (members.empty()) continue;
    std::vector<std::vector<double>> masses =
        backend.RangeHistograms(tables.tables[t], offsets, likelihood.num_bins());
    for (std::size_t m = 0; m < members.size(); ++m) {
      std::vector<double>& mass = masses[m];
      const double total = std::accumulate(mass.begin(), mass.end(), 0.0);
      if (total > 0) {
        for (double& value : mass) value /= total;
      }
      expected[members[m]] = prior_entropy - MutualInformation(mass, likelihood);
    }
  }
  return expected;
}

}  // namespace

EntropyReport ComputeExpectedEntropies(ComputeBackend& backend, const GridMap& grid_map,
                                       const SensorModel& model, const EntropyRequest& request) {
  EntropyReport report;
  report.method = request.method;
  report.sensors = request.sensors;
  if (report.sensors.empty()) {
    report.sensors.resize(model.rig.beams.size());
    std::iota(report.sensors.begin(), report.sensors.end(), 0);
  }
  const Stopwatch stopwatch;
  // H of the belief normalised in double: H = H_raw / T + ln T with T = Σ Bel, so
  // that float rounding of the stored belief's sum does not reach the result.
  const double total = backend.TotalMass();
  report.prior_entropy = total > 0 ? backend.Entropy() / total + std::log(total) : 0.0;
  bool on_host = false;
  switch (request.method) {
    case EntropyMethod::kExhaustive:
      report.expected_entropy = ExhaustiveEntropies(backend, model, report.sensors);
      on_host = !backend.Supports(BackendOp::kExhaustiveEntropy);
      break;
    case EntropyMethod::kExact:
      report.expected_entropy =
          ExactEntropies(backend, model, report.sensors, report.prior_entropy);
      on_host = !backend.Supports(BackendOp::kRangeHistogram);
      break;
    case EntropyMethod::kGaussian:
      report.gaussian =
          GaussianExpectedEntropies(backend.GetBelief(), total, grid_map, model, report.sensors,
                                    report.prior_entropy, request.mixture);
      report.expected_entropy = report.gaussian->expected_entropy;
      on_host = true;
      if (request.gaussian_fallback) report.fallback = report.gaussian->Distrust(request.trust);
      if (!report.fallback.empty()) {
        report.expected_entropy =
            ExactEntropies(backend, model, report.sensors, report.prior_entropy);
        on_host = !backend.Supports(BackendOp::kRangeHistogram);
      }
      break;
  }
  report.ran_on = on_host ? "host" : backend.Describe();
  report.time_ms = stopwatch.Milliseconds();
  report.best = ArgMin(report.sensors, report.expected_entropy);

  if (request.validate) {
    const Stopwatch reference_stopwatch;
    const std::vector<double> exhaustive = ExhaustiveEntropies(backend, model, report.sensors);
    report.validation =
        CompareWithExhaustive(report, exhaustive, reference_stopwatch.Milliseconds());
  }
  return report;
}

std::vector<double> InformationByHistograms(BeliefFilter& filter, const LikelihoodTable& likelihood,
                                            const std::vector<int>& sensors) {
  std::vector<double> information;
  for (int k : sensors) {
    std::vector<double> mass = filter.RangeHistogram(k);
    double total = 0;
    for (double m : mass) total += m;
    if (total > 0) {
      for (double& m : mass) m /= total;
    }
    information.push_back(MutualInformation(mass, likelihood));
  }
  return information;
}

EntropyReport ComputeExpectedEntropiesByHistograms(BeliefFilter& filter,
                                                   const LikelihoodTable& likelihood,
                                                   const std::vector<int>& sensors) {
  EntropyReport report;
  report.method = EntropyMethod::kExact;
  report.ran_on = filter.Describe();
  report.sensors = sensors;
  const Stopwatch stopwatch;
  report.prior_entropy = filter.Entropy();
  for (double information : InformationByHistograms(filter, likelihood, sensors))
    report.expected_entropy.push_back(report.prior_entropy - information);
  report.time_ms = stopwatch.Milliseconds();
  report.best = ArgMin(report.sensors, report.expected_entropy);
  return report;
}

EntropyValidation CompareWithExhaustive(const EntropyReport& report,
                                        const std::vector<double>& exhaustive,
                                        double exhaustive_ms) {
  EntropyValidation v;
  v.exhaustive = exhaustive;
  v.exhaustive_ms = exhaustive_ms;
  for (std::size_t i = 0; i < v.exhaustive.size(); ++i) {
    const double deviation = std::fabs(report.expected_entropy[i] - v.exhaustive[i]);
    v.max_abs_deviation = std::max(v.max_abs_deviation, deviation);
    if (v.exhaustive[i] != 0) {
      v.max_rel_deviation = std::max(v.max_rel_deviation, deviation / std::fabs(v.exhaustive[i]));
    }
  }
  v.exhaustive_best = ArgMin(report.sensors, v.exhaustive);
  v.best_agrees = v.exhaustive_best == report.best;
  return v;
}

}  // namespace amloc
