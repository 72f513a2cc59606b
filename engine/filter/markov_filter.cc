#include "engine/filter/markov_filter.h"

#include <numeric>
#include <stdexcept>
#include <string>

namespace amloc {

SensorModel BuildSensorModel(const GridMap& grid_map, const SensorRig& rig,
                             const BeamModelParams& params) {
  return SensorModel{rig, std::make_shared<RangeTableSet>(BuildRangeTables(grid_map, rig)),
                     LikelihoodTable(rig.binning, params)};
}

MarkovFilter::MarkovFilter(std::shared_ptr<const GridMap> grid_map,
                           std::shared_ptr<const SensorModel> model,
                           std::unique_ptr<ComputeBackend> backend, const OdometryNoise& noise)
    : grid_map_(std::move(grid_map)),
      model_(std::move(model)),
      backend_(std::move(backend)),
      noise_(noise) {
  ResetUniform();
}

void MarkovFilter::ResetUniform() {
  backend_->SetBelief(UniformBelief(grid_map_->geometry, grid_map_->free.data()));
}

void MarkovFilter::SetBelief(const Belief& belief) { backend_->SetBelief(belief); }

Belief& MarkovFilter::EditableBelief() {
  // Every backend's belief is a member it owns and changes (FilterBackend::SetBelief
  // takes it back), so writing through it is sound.
  return const_cast<Belief&>(backend_->GetBelief());
}

double MarkovFilter::Predict(const OdometryIncrement& increment) {
  const UpdateResult result =
      backend_->ApplyMotion(PlanMotion(increment, noise_, grid_map_->geometry));
  if (result.mass_kept <= 0) {
    ++resets_;
    ResetUniform();
  }
  return result.mass_kept;
}

ReadingCounts MarkovFilter::Correct(const std::vector<double>& ranges) {
  std::vector<int> sensors(ranges.size());
  std::iota(sensors.begin(), sensors.end(), 0);
  return CorrectBeams(sensors, ranges);
}

ReadingCounts MarkovFilter::CorrectBeam(int k, double range) { return CorrectBeams({k}, {range}); }

std::vector<double> MarkovFilter::RangeHistogram(int k) {
  const RangeTableSet& tables = *model_->tables;
  return backend_->RangeHistograms(tables.tables[tables.beam_table[k]], {tables.beam_offset[k]},
                                   model_->likelihood.num_bins())[0];
}

std::vector<BeamLikelihood> ReadingLikelihoods(const SensorModel& model,
                                               const std::vector<int>& sensors,
                                               const std::vector<double>& ranges,
                                               ReadingCounts& counts) {
  std::vector<BeamLikelihood> beams;
  const RangeBinning& binning = model.rig.binning;
  for (std::size_t i = 0; i < sensors.size() && i < ranges.size(); ++i) {
    const int k = sensors[i];
    if (k < 0 || k >= static_cast<int>(model.tables->beam_table.size())) {
      throw std::out_of_range("MarkovFilter: no sensor " + std::to_string(k));
    }
    switch (ClassifyReading(ranges[i], binning)) {
      case ReadingClass::kNotFinite:
        ++counts.not_finite;
        continue;
      case ReadingClass::kNonPositive:
        ++counts.non_positive;
        continue;
      case ReadingClass::kBeyondMax:
        ++counts.beyond_max;
        continue;
      case ReadingClass::kValid:
        break;
    }
    ++counts.used;
    beams.push_back(BeamLikelihood{model.tables->beam_table[k], model.tables->beam_offset[k],
                                   model.likelihood.LogRow(binning.BinOf(ranges[i]))});
  }
  return beams;
}

ReadingCounts MarkovFilter::CorrectBeams(const std::vector<int>& sensors,
                                         const std::vector<double>& ranges) {
  ReadingCounts counts;
  const std::vector<BeamLikelihood> beams = ReadingLikelihoods(*model_, sensors, ranges, counts);
  if (beams.empty()) return counts;
  if (backend_->ApplyBeams(beams).mass_kept <= 0) {
    ++resets_;
    ResetUniform();
  }
  return counts;
}

}  // namespace amloc
