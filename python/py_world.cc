#include "python/py_world.h"

#include <pybind11/pybind11.h>

#include <cmath>
#include <string>
#include <utility>

#include "engine/entropy/entropy_scheduler.h"
#include "engine/filter/motion_model.h"
#include "engine/sensor/sensor_rig.h"

namespace amloc::python {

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
  filter_->Predict(IncrementBetween(from, to));
}

ReadingCounts PyFilter::Correct(const std::vector<double>& ranges) {
  if (ranges.size() != world_->world().model->rig.beams.size()) {
    Raise(MakeError("", 0, "ranges",
                    "expected " + std::to_string(world_->world().model->rig.beams.size()) +
                        " readings (one per sensor), got " + std::to_string(ranges.size())));
  }
  return filter_->Correct(ranges);
}

ReadingCounts PyFilter::CorrectBeam(int k, double range) {
  const int sensors = static_cast<int>(world_->world().model->rig.beams.size());
  if (k < 0 || k >= sensors) {
    Raise(MakeError("", 0, "k", "sensor " + std::to_string(k) + " of " + std::to_string(sensors)));
  }
  return filter_->CorrectBeam(k, range);
}

std::vector<double> PyFilter::ExpectedEntropy(EntropyMethod method,
                                              const std::vector<int>& sensors) {
  EntropyRequest request;
  request.method = method;
  request.sensors = sensors;
  const int count = static_cast<int>(world_->world().model->rig.beams.size());
  for (int k : sensors) {
    if (k < 0 || k >= count)
      Raise(MakeError("", 0, "sensors",
                      "sensor " + std::to_string(k) + " of " + std::to_string(count)));
  }
  const World& w = world_->world();
  return ComputeExpectedEntropies(filter_->backend(), *w.grid_map, *w.model, request)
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
  double total = 0;
  std::size_t k = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      float* row = belief.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix, ++k) {
        if (!std::isfinite(values[k]) || values[k] < 0) {
          Raise(MakeError("", 0, "belief",
                          "value at (theta " + std::to_string(it) + ", y " + std::to_string(iy) +
                              ", x " + std::to_string(ix) + ") is not a probability"));
        }
        row[ix] = values[k];
        total += values[k];
      }
    }
  }
  if (!(total > 0)) Raise(MakeError("", 0, "belief", "holds no mass"));
  for (std::size_t i = 0; i < g.padded_size(); ++i)
    belief.data()[i] = static_cast<float>(belief.data()[i] / total);
  filter_->SetBelief(belief);
}

}  // namespace amloc::python
