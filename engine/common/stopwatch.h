// Wall-clock timing of the engine's steps (reported, never used to decide).
#ifndef AMLOC_ENGINE_COMMON_STOPWATCH_H_
#define AMLOC_ENGINE_COMMON_STOPWATCH_H_

#include <chrono>

namespace amloc {

// Measures the time since it was made (or last restarted).
class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;

  Stopwatch() : start_(Clock::now()) {}

  // Starts counting again from now.
  void Restart() { start_ = Clock::now(); }
  // Returns the seconds since the start.
  double Seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  // Returns the milliseconds since the start.
  double Milliseconds() const { return 1000.0 * Seconds(); }

 private:
  Clock::time_point start_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_COMMON_STOPWATCH_H_
