// Wall-clock timing of the engine's own work (decision and validation times).
#ifndef AMLOC_ENGINE_COMMON_STOPWATCH_H_
#define AMLOC_ENGINE_COMMON_STOPWATCH_H_

#include <chrono>

namespace amloc {

// Measures the time since it was started (on construction or by Restart).
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}

  // Starts measuring again from now.
  void Restart() { start_ = std::chrono::steady_clock::now(); }
  // Returns the milliseconds since the start.
  double ElapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_COMMON_STOPWATCH_H_
