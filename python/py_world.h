// What the Python module `amloc` wraps: a world (map, grid, sensor model) built
// from keyword options, and a filter in it stepped by hand. Errors become
// Python exceptions (ValueError) carrying the engine's message, which names the
// file, line and field at fault.
#ifndef AMLOC_PYTHON_PY_WORLD_H_
#define AMLOC_PYTHON_PY_WORLD_H_

#include <memory>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/entropy/expected_entropy.h"
#include "engine/filter/markov_filter.h"
#include "engine/log/scan_reader.h"
#include "engine/world/world.h"

namespace amloc::python {

// Throws ValueError with `error`'s message.
[[noreturn]] void Raise(const Error& error);

// Returns the value of `result`, or raises its error.
template <typename T>
T ValueOrRaise(Result<T> result) {
  if (!result.ok()) Raise(result.error());
  return std::move(result).value();
}

// The world of one map, grid and sensor.
class PyWorld {
 public:
  // Builds the world of `options`; the laser's beams from the first scan of
  // `log_path` when given (else 180 beams 1° apart).
  PyWorld(const WorldOptions& options, const std::string& log_path);

  const WorldOptions& options() const { return options_; }
  const World& world() const { return world_; }
  const GridGeometry& geometry() const { return world_.grid_map->geometry; }
  // Returns the ranges of `scan` in the order of the rig's sensors.
  std::vector<double> Readings(const ScanEvent& scan) const;

 private:
  WorldOptions options_;
  World world_;
};

// A dense filter in a world, uniform at the start.
class PyFilter {
 public:
  explicit PyFilter(std::shared_ptr<const PyWorld> world);

  // The motion update for odometry from pose `from` to pose `to` (x, y, θ).
  void Predict(const Pose2& from, const Pose2& to);
  // The sensor update by every sensor's reading (rig order).
  ReadingCounts Correct(const std::vector<double>& ranges);
  // The sensor update by sensor `k` alone.
  ReadingCounts CorrectBeam(int k, double range);
  // Returns E_k[H] for `sensors` (empty: all) by `method`; gaussian gives exact's
  // values where its check distrusts the mixture, unless `fallback` is false.
  std::vector<double> ExpectedEntropy(EntropyMethod method, const std::vector<int>& sensors,
                                      bool fallback);
  // Replaces the belief by `values`, (nθ, ny, nx) in C order, normalised.
  void SetBelief(const float* values, std::size_t count);
  // Returns the belief to write in place; EndBeliefEdit() must follow, and
  // every other call is refused until it does.
  Belief& BeginBeliefEdit();
  // Normalises the edited belief in place and has the filter take it up. A
  // value that is not a probability, or no mass at all, resets the belief to
  // uniform and raises, naming the cell.
  void EndBeliefEdit();

  // Returns the filter; refused while the belief is being edited.
  MarkovFilter& filter();
  const std::shared_ptr<const PyWorld>& world() const { return world_; }

 private:
  std::shared_ptr<const PyWorld> world_;
  std::unique_ptr<MarkovFilter> filter_;
  bool editing_ = false;
};

}  // namespace amloc::python

#endif  // AMLOC_PYTHON_PY_WORLD_H_
