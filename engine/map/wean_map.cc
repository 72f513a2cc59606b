// The CMU Wean Hall map (16-831 "beesoft" format), plain or gzip-compressed:
//
//   robot_specifications->global_mapsize_x   8000     (cm)
//   robot_specifications->global_mapsize_y   8000     (cm)
//   robot_specifications->resolution         10       (cm per cell)
//   robot_specifications->autoshifted_x      0
//   robot_specifications->autoshifted_y      0
//   <blank>
//   global_map[0]: <size_y> <size_x>
//   size_x lines of size_y values: -1 unknown, else P(cell is free)
//
// Axis convention: line i of the data holds x = i, and value j on it is y = j
// (map cell (col, row) = (i, j)). This is how the course's reference reader
// bee-map.c reads it (`sscanf(line, "global_map[0]: %d %d", &size_y, &size_x)`,
// then `for x < size_x, for y < size_y: fscanf → prob[x][y]`); reading line = y
// instead would mirror the building. We checked the handedness against
// robotdata1.log: laser scans stitched by odometry over ~15 m (scans 0–276,
// 120–369, 300–525) and matched against the map over all poses fit this
// convention with a mean wall distance of 7.8, 9.0 and 9.1 cm, the mirrored one
// 11.8, 11.3 and 10.1 cm; and the best poses of windows 0 and 120 agree with the
// odometry between them to 0.75 m / 9° here, against 5.6 m / 169° mirrored.
// (Rotations of the data by multiples of 90° fit equally; this one keeps
// bee-map's indices.)
#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/map/map_loader.h"

namespace amloc {
namespace {

// A value at or above this probability of being free makes the cell free.
constexpr double kWeanFreeThreshold = 0.8;
// A value at or below this probability of being free makes the cell occupied.
constexpr double kWeanOccupiedThreshold = 0.2;
// Values may exceed 1 by this much (rounding in the file) and still count as 1.
constexpr double kWeanValueSlack = 1e-6;
// A longer line is refused (an 800-value line is about 5.6 kB).
constexpr std::size_t kMaxLineBytes = std::size_t{64} << 20;
// The header must end within this many lines.
constexpr int kMaxHeaderLines = 50;

struct GzCloser {
  void operator()(gzFile f) const {
    if (f != nullptr) gzclose(f);
  }
};
using GzPtr = std::unique_ptr<std::remove_pointer_t<gzFile>, GzCloser>;

// Reads lines of any length from a plain or gzip file, counting them.
class LineReader {
 public:
  explicit LineReader(gzFile f) : f_(f) {}

  enum class Status { kOk, kEof, kTooLong, kError };

  // Reads the next line (without its newline) into `line`.
  Status Next(std::string* line) {
    line->clear();
    char chunk[8192];
    bool any = false;
    while (gzgets(f_, chunk, sizeof(chunk)) != nullptr) {
      any = true;
      const std::size_t n = std::strlen(chunk);
      line->append(chunk, n);
      if (line->size() > kMaxLineBytes) return Status::kTooLong;
      if (n > 0 && chunk[n - 1] == '\n') break;
    }
    if (!any) {
      int err = Z_OK;
      gzerror(f_, &err);
      return (err == Z_OK || err == Z_BUF_ERROR) ? Status::kEof : Status::kError;
    }
    ++line_number_;
    while (!line->empty() && (line->back() == '\n' || line->back() == '\r')) line->pop_back();
    return Status::kOk;
  }

  int line_number() const { return line_number_; }
  std::string ErrorText() const {
    int err = Z_OK;
    const char* text = gzerror(f_, &err);
    return text != nullptr ? text : "read error";
  }

 private:
  gzFile f_;
  int line_number_ = 0;
};

bool IsBlank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

// Parses `text` as a whole decimal number; false unless all of it is consumed.
bool ParseDouble(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE) return false;
  *out = v;
  return true;
}

bool ParseInt(const std::string& text, long* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE) return false;
  *out = v;
  return true;
}

// Returns the cell state for one value of the file.
CellState ClassifyWean(double p_free) {
  if (p_free < 0) return CellState::kUnknown;
  if (p_free >= kWeanFreeThreshold) return CellState::kFree;
  if (p_free <= kWeanOccupiedThreshold) return CellState::kOccupied;
  return CellState::kUnknown;
}

}  // namespace

Result<OccupancyMap> LoadWeanMap(const std::string& dat_path) {
  GzPtr file(gzopen(dat_path.c_str(), "rb"));  // Reads plain files transparently.
  if (!file) return MakeError(dat_path, 0, "", "cannot open map file");
  gzbuffer(file.get(), 1 << 16);
  LineReader reader(file.get());
  std::string line;

  // Header: "robot_specifications->KEY VALUE" lines, then "global_map[0]: A B".
  double resolution_cm = -1;
  long size_y = -1, size_x = -1;
  while (size_x < 0) {
    const LineReader::Status status = reader.Next(&line);
    if (status == LineReader::Status::kEof) {
      return MakeError(dat_path, reader.line_number(), "global_map[0]",
                       "file ended before the 'global_map[0]: <size_y> <size_x>' header line");
    }
    if (status == LineReader::Status::kTooLong) {
      return MakeError(dat_path, reader.line_number() + 1, "header", "line too long");
    }
    if (status != LineReader::Status::kOk) {
      return MakeError(dat_path, reader.line_number() + 1, "",
                       "cannot read: " + reader.ErrorText());
    }
    if (reader.line_number() > kMaxHeaderLines) {
      return MakeError(dat_path, reader.line_number(), "global_map[0]",
                       "no 'global_map[0]:' line within the first " +
                           std::to_string(kMaxHeaderLines) + " lines; not a Wean map");
    }
    if (IsBlank(line)) continue;
    const std::string_view kMapKey = "global_map[0]:";
    char key[128] = {0}, value[128] = {0}, extra[2] = {0};
    if (line.compare(0, kMapKey.size(), kMapKey) == 0) {
      char a[64] = {0}, b[64] = {0};
      const int n = std::sscanf(line.c_str() + kMapKey.size(), "%63s %63s %1s", a, b, extra);
      if (n != 2 || !ParseInt(a, &size_y) || !ParseInt(b, &size_x) || size_x <= 0 || size_y <= 0) {
        return MakeError(dat_path, reader.line_number(), "global_map[0]",
                         "expected two positive sizes, got '" + line.substr(0, 80) + "'");
      }
      // Each size is bounded before the product, which could otherwise overflow.
      if (size_x > (1 << 28) || size_y > (1 << 28) ||
          std::int64_t{size_x} * size_y > (std::int64_t{1} << 28)) {
        return MakeError(dat_path, reader.line_number(), "global_map[0]",
                         "map of " + std::to_string(size_x) + " x " + std::to_string(size_y) +
                             " cells is too large");
      }
      continue;
    }
    const int n = std::sscanf(line.c_str(), "%127s %127s %1s", key, value, extra);
    const std::string name = key;
    const std::string_view kPrefix = "robot_specifications->";
    if (n < 1 || name.compare(0, kPrefix.size(), kPrefix) != 0) {
      return MakeError(dat_path, reader.line_number(), "header",
                       "expected 'robot_specifications->NAME VALUE' or 'global_map[0]: …', got '" +
                           line.substr(0, 80) + "'");
    }
    const std::string field = name.substr(kPrefix.size());
    double number = 0;
    if (n != 2 || !ParseDouble(value, &number) || !std::isfinite(number)) {
      return MakeError(dat_path, reader.line_number(), field, "expected one number");
    }
    if (field == "resolution") {
      if (number <= 0) {
        return MakeError(dat_path, reader.line_number(), field,
                         "must be a positive number of centimetres");
      }
      resolution_cm = number;
    }
  }
  if (resolution_cm <= 0) {
    return MakeError(dat_path, 0, "resolution",
                     "header has no 'robot_specifications->resolution' line");
  }

  OccupancyMap map;
  map.width = static_cast<int>(size_x);
  map.height = static_cast<int>(size_y);
  map.resolution = resolution_cm / 100.0;
  map.source = dat_path;
  map.cells.assign(static_cast<std::size_t>(size_x) * size_y, CellState::kUnknown);

  // Data: line x holds values for y = 0 .. size_y - 1.
  long x = 0;
  while (x < size_x) {
    const LineReader::Status status = reader.Next(&line);
    if (status == LineReader::Status::kEof) {
      return MakeError(dat_path, reader.line_number(), "global_map",
                       "truncated: expected " + std::to_string(size_x) + " rows of " +
                           std::to_string(size_y) + " values, file ends after " +
                           std::to_string(x));
    }
    if (status == LineReader::Status::kTooLong) {
      return MakeError(dat_path, reader.line_number() + 1, "global_map", "line too long");
    }
    if (status != LineReader::Status::kOk) {
      return MakeError(dat_path, reader.line_number() + 1, "global_map",
                       "cannot read: " + reader.ErrorText());
    }
    if (IsBlank(line)) continue;
    const char* p = line.c_str();
    long y = 0;
    while (true) {
      while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
      if (*p == '\0') break;
      const char* start = p;
      while (*p != '\0' && *p != ' ' && *p != '\t' && *p != '\r') ++p;
      const std::string token(start, p);
      const std::string where = "value " + std::to_string(y + 1) + " (x " + std::to_string(x) +
                                ", y " + std::to_string(y) + ")";
      if (y >= size_y) {
        return MakeError(dat_path, reader.line_number(), "global_map",
                         "row has more than " + std::to_string(size_y) + " values");
      }
      double v = 0;
      if (!ParseDouble(token, &v) || std::isnan(v)) {
        return MakeError(dat_path, reader.line_number(), "global_map",
                         where + ": '" + token.substr(0, 40) + "' is not a number");
      }
      if (v > 1 + kWeanValueSlack) {
        return MakeError(dat_path, reader.line_number(), "global_map",
                         where + ": " + token.substr(0, 40) +
                             " is not a probability (expected -1 or a value in [0, 1])");
      }
      map.cells[static_cast<std::size_t>(y) * map.width + x] = ClassifyWean(v);
      ++y;
    }
    if (y != size_y) {
      return MakeError(
          dat_path, reader.line_number(), "global_map",
          "row has " + std::to_string(y) + " values, expected " + std::to_string(size_y));
    }
    ++x;
  }
  return map;
}

}  // namespace amloc
