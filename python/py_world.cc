#include "python/py_world.h"

#include <pybind11/pybind11.h>

#include <cmath>
#include <string>
#include <utility>

#include "engine/entropy/entropy_scheduler.h"
#include "engine/filter/motion_model.h"
#include "engine/sensor/sensor_rig.h"

namespace amloc::python {
namespace {

// Scales `belief` to a total of 1. Errors: a cell that is not a finite,
// non-negative number (named by its indices), or no mass at all.
Status NormaliseInPlace(Belief& belief) {
  const GridGeometry& g = belief.geometry();
  double total = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      const float* row = belief.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (!std::isfinite(row[ix]) || row[ix] < 0) {
          return MakeError("", 0, "belief",
                           "value at (theta " + std::to_string(it) + ", y " + std::to_string(iy) +
                               ", x " + std::to_string(ix) + ") is not a probability");
        }
        total += row[ix];
      }
    }
  }
  if (!(total > 0)) return MakeError("", 0, "belief", "holds no mass");
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      float* row = belief.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix) row[ix] = static_cast<float>(row[ix] / total);
    }
  }
  return Status();
}

}  // namespace

void Raise(const Error& error) { throw pybind11::value_error(error.ToString()); }

PyWorld::PyWorld(const WorldOptions& options, const std::string& log_path) : options_(options) {
  const SensorRig rig = ValueOrRaise(RigOfOptions(options_, log_path));
  world_ = ValueOrRaise(BuildWorld(options_, rig));
}

std::vector<double> PyWorld::Readings(const ScanEvent& scan) const {
  return ReadingsInRigOrder(world_.model->rig, scan);
}

PyFilter::PyFilter(std::shared_ptr<const PyWorld> world)
    : world_(std::move(world)), filter_(MakeFilter(world_->world(), world_->options(), {})) {}

void PyFilter::Predict(const Pose2& from, const Pose2& to) {
  filter().Predict(IncrementBetween(from, to));
}

ReadingCounts PyFilter::Correct(const std::vector<double>& ranges) {
  if (ranges.size() != world_->world().model->rig.beams.size()) {
    Raise(MakeError("", 0, "ranges",
                    "expected " + std::to_string(world_->world().model->rig.beams.size()) +
                        " readings (one per sensor), got " + std::to_string(ranges.size())));
  }
  return filter().Correct(ranges);
}

ReadingCounts PyFilter::CorrectBeam(int k, double range) {
  const int sensors = static_cast<int>(world_->world().model->rig.beams.size());
  if (k < 0 || k >= sensors) {
    Raise(MakeError("", 0, "k", "sensor " + std::to_string(k) + " of " + std::to_string(sensors)));
  }
  return filter().CorrectBeam(k, range);
}

std::vector<double> PyFilter::ExpectedEntropy(EntropyMethod method, const std::vector<int>& sensors,
                                              bool fallback) {
  EntropyRequest request;
  request.method = method;
  request.sensors = sensors;
  request.gaussian_fallback = fallback;
  const int count = static_cast<int>(world_->world().model->rig.beams.size());
  for (int k : sensors) {
    if (k < 0 || k >= count)
      Raise(MakeError("", 0, "sensors",
                      "sensor " + std::to_string(k) + " of " + std::to_string(count)));
  }
  const World& w = world_->world();
  return ComputeExpectedEntropies(filter().backend(), *w.grid_map, *w.model, request)
      .expected_entropy;
}

void PyFilter::SetBelief(const float* values, std::size_t count) {
  const GridGeometry& g = world_->geometry();
  if (count != g.cells()) {
    Raise(MakeError("", 0, "belief",
                    "expected " + std::to_string(g.cells()) + " values (" +
                        std::to_string(g.ntheta()) + " x " + std::to_string(g.ny()) + " x " +
                        std::to_string(g.nx()) + "), got " + std::to_string(count)));
  }
  Belief belief(g);
  std::size_t k = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      float* row = belief.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix) row[ix] = values[k++];
    }
  }
  const Status normalised = NormaliseInPlace(belief);
  if (!normalised.ok()) Raise(normalised.error());
  filter().SetBelief(belief);
}

Belief& PyFilter::BeginBeliefEdit() {
  Belief& belief = filter().EditableBelief();
  editing_ = true;
  return belief;
}

void PyFilter::EndBeliefEdit() {
  editing_ = false;
  const Status normalised = NormaliseInPlace(filter_->EditableBelief());
  if (!normalised.ok()) {
    filter_->ResetUniform();
    Error e = normalised.error();
    e.message += "; the belief was reset to uniform";
    Raise(e);
  }
  filter_->CommitEditedBelief();
}

MarkovFilter& PyFilter::filter() {
  if (editing_) Raise(MakeError("", 0, "belief", "is being edited: leave edit_belief() first"));
  return *filter_;
}

}  // namespace amloc::python
