// What a study over a recorded log reports while it runs (printing is the caller's).
#ifndef AMLOC_ENGINE_APP_STUDY_PROGRESS_H_
#define AMLOC_ENGINE_APP_STUDY_PROGRESS_H_

#include <functional>
#include <string>

namespace amloc {

struct StudyProgress {
  int run = 0;          // 1-based run in progress (a grid, or a policy run)
  int runs = 0;         // runs in the study
  std::string label;    // the run, e.g. "0.2 m x 72"
  int step = 0;         // updates done in this run
  int steps = 0;        // updates expected in this run
  std::string message;  // a warning or a note (a refused grid); else empty
};

using StudyProgressCallback = std::function<void(const StudyProgress&)>;

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_STUDY_PROGRESS_H_
