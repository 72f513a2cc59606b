// Log surgery for the studies: slicing a log at a scan, and splicing two pieces
// of a log with continuous odometry (a kidnapped robot). Works on the text lines
// (CARMEN or Wean, plain or gzip), so everything but the edited fields is kept.
#ifndef AMLOC_ENGINE_LOG_LOG_SURGERY_H_
#define AMLOC_ENGINE_LOG_LOG_SURGERY_H_

#include <string>

#include "engine/common/status.h"
#include "engine/log/sensor_kind.h"

namespace amloc {

// Writes the lines of the log at `in` that belong to scans [first, first + count)
// of `kind` (count ≤ 0: to the end) to `out` as plain text, keeping the PARAM and
// comment lines of the head; the lines after a scan's message (its TRUEPOS, the
// next odometry) belong to that scan.
Status WriteLogSlice(const std::string& in, SensorKind kind, int first, int count,
                     const std::string& out);

// Two pieces of a CARMEN log: scans [first_begin, first_end) then scans
// [second_begin, second_end), 0-based.
struct SpliceSpec {
  int first_begin = 0, first_end = 0;
  int second_begin = 0, second_end = 0;
};

// Writes a kidnapped-robot log: the first piece as is, then the second with its
// odometry (ODOM, FLASER and ROBOTLASER1 poses, TRUEPOS odometry fields) moved
// rigidly so that it continues from the first piece's last odometry pose and its
// timestamps shifted to follow on, while its TRUEPOS poses stay the real ones.
// Errors: an unreadable log, a piece outside the log, a malformed line.
Status WriteSplicedLog(const std::string& in, const SpliceSpec& spec, const std::string& out);

}  // namespace amloc

#endif  // AMLOC_ENGINE_LOG_LOG_SURGERY_H_
