#include "engine/log/log_surgery.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "engine/common/pose.h"
#include "engine/io/atomic_file.h"
#include "engine/log/log_reader.h"

namespace amloc {
namespace {

// Splits a line at whitespace.
std::vector<std::string> Tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> tokens;
  std::string token;
  while (in >> token) tokens.push_back(token);
  return tokens;
}

// Whether a log line's first token starts a scan of `kind`.
bool IsScanMessage(const std::string& name, SensorKind kind) {
  if (kind == SensorKind::kSonar) return name == "SONAR";
  return name == "FLASER" || name == "ROBOTLASER1" || name == "L";
}

bool IsHeaderLine(const std::string& name) {
  return name.empty() || name[0] == '#' || name == "PARAM";
}

// The log's lines, each tagged with the 0-based scan it belongs to (−1 before the first).
struct TaggedLine {
  std::string text;
  std::vector<std::string> tokens;
  int scan = -1;
  int number = 0;  // 1-based line number
};

Result<std::vector<TaggedLine>> ReadTaggedLines(const std::string& path, SensorKind kind) {
  Result<std::unique_ptr<LineSource>> source = OpenLineSource(path);
  if (!source.ok()) return source.error();
  std::vector<TaggedLine> lines;
  int scan = -1, number = 0;
  while (std::optional<std::string> line = source.value()->NextLine()) {
    TaggedLine tagged;
    tagged.text = *line;
    tagged.tokens = Tokens(*line);
    tagged.number = ++number;
    if (!tagged.tokens.empty() && IsScanMessage(tagged.tokens[0], kind)) ++scan;
    tagged.scan = scan;
    lines.push_back(std::move(tagged));
  }
  if (!source.value()->status().ok()) return source.value()->status().error();
  return lines;
}

Status WriteLines(const std::string& out, const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return WriteTextFileAtomically(out, text);
}

}  // namespace

Status WriteLogSlice(const std::string& in, SensorKind kind, int first, int count,
                     const std::string& out) {
  Result<std::vector<TaggedLine>> lines = ReadTaggedLines(in, kind);
  if (!lines.ok()) return lines.error();
  const int end = count > 0 ? first + count : std::numeric_limits<int>::max();
  std::vector<std::string> kept;
  for (const TaggedLine& line : lines.value()) {
    const std::string name = line.tokens.empty() ? "" : line.tokens[0];
    if ((line.scan < first && IsHeaderLine(name)) || (line.scan >= first && line.scan < end)) {
      kept.push_back(line.text);
    }
  }
  return WriteLines(out, kept);
}

Status WriteSplicedLog(const std::string& in, const SpliceSpec& spec, const std::string& out) {
  if (spec.first_begin < 0 || spec.first_end <= spec.first_begin || spec.second_begin < 0 ||
      spec.second_end <= spec.second_begin) {
    return MakeError(in, 0, "splice", "empty or negative piece");
  }
  Result<std::vector<TaggedLine>> read = ReadTaggedLines(in, SensorKind::kLaser);
  if (!read.ok()) return read.error();
  const std::vector<TaggedLine>& lines = read.value();
  const int scans = lines.empty() ? 0 : lines.back().scan + 1;
  if (spec.first_end > scans || spec.second_end > scans) {
    return MakeError(in, 0, "splice", "piece beyond the log's " + std::to_string(scans) + " scans");
  }
  // Where a pose sits in a line: the index of its x field, or −1.
  const auto robot_odom_index = [](const std::vector<std::string>& t) -> int {
    if (t[0] == "FLASER" && t.size() > 2) return 5 + std::stoi(t[1]);
    if (t[0] == "ROBOTLASER1" && t.size() > 9) {
      const int n = std::stoi(t[8]);
      const int n_rem = std::stoi(t.at(9 + n));
      return 13 + n + n_rem;
    }
    return -1;
  };
  const auto pose_at = [](const std::vector<std::string>& t, int i) {
    return Pose2{std::stod(t.at(i)), std::stod(t.at(i + 1)), std::stod(t.at(i + 2))};
  };
  // The two anchor poses and times: the first piece's last scan, the second's first.
  std::optional<Pose2> last_a, first_b;
  std::optional<double> time_a, time_b, time_b_next;
  for (const TaggedLine& line : lines) {
    const auto& t = line.tokens;
    if (t.empty() || !IsScanMessage(t[0], SensorKind::kLaser)) continue;
    const int at = robot_odom_index(t);
    if (at < 0)
      return MakeError(in, line.number, t[0], "splicing needs CARMEN FLASER or ROBOTLASER1 scans");
    try {
      if (line.scan == spec.first_end - 1) {
        last_a = pose_at(t, at);
        time_a = std::stod(t.at(t.size() - 3));
      } else if (line.scan == spec.second_begin) {
        first_b = pose_at(t, at);
        time_b = std::stod(t.at(t.size() - 3));
      } else if (line.scan == spec.second_begin + 1) {
        time_b_next = std::stod(t.at(t.size() - 3));
      }
    } catch (const std::exception&) {
      return MakeError(in, line.number, t[0], "malformed pose or timestamp");
    }
  }
  if (!last_a || !first_b) return MakeError(in, 0, "splice", "anchor scans not found");
  // move = last_a ∘ first_b⁻¹ maps the second piece's odometry frame onto the first's.
  const Pose2 move = Compose(*last_a, Inverse(*first_b));
  const double period = time_b_next ? std::max(0.0, *time_b_next - *time_b) : 0.0;
  const double time_shift = *time_a + (period > 0 ? period : 0.1) - *time_b;

  std::vector<std::string> kept;
  for (const TaggedLine& line : lines) {
    const std::string name = line.tokens.empty() ? "" : line.tokens[0];
    const bool header = line.scan < spec.first_begin && IsHeaderLine(name);
    if (header || (line.scan >= spec.first_begin && line.scan < spec.first_end)) {
      kept.push_back(line.text);
      continue;
    }
    if (line.scan < spec.second_begin || line.scan >= spec.second_end || IsHeaderLine(name))
      continue;
    std::vector<std::string> t = line.tokens;
    std::vector<int> poses;  // indices of the x fields of odometry-frame poses
    if (name == "ODOM") {
      poses = {1};
    } else if (name == "FLASER" || name == "ROBOTLASER1") {
      const int robot = robot_odom_index(t);
      poses = {robot - 3, robot};  // laser pose, then robot pose
    } else if (name == "TRUEPOS") {
      poses = {4};
    }
    try {
      for (int i : poses) {
        const Pose2 moved = Compose(move, pose_at(t, i));
        char text[3][32];
        std::snprintf(text[0], sizeof(text[0]), "%.6f", moved.x);
        std::snprintf(text[1], sizeof(text[1]), "%.6f", moved.y);
        std::snprintf(text[2], sizeof(text[2]), "%.6f", moved.theta);
        for (int k = 0; k < 3; ++k) t.at(i + k) = text[k];
      }
      if (t.size() >= 4) {
        for (std::size_t i : {t.size() - 3, t.size() - 1}) {
          char text[32];
          std::snprintf(text, sizeof(text), "%.6f", std::stod(t[i]) + time_shift);
          t[i] = text;
        }
      }
    } catch (const std::exception&) {
      return MakeError(in, line.number, name, "malformed pose or timestamp");
    }
    std::string joined;
    for (const std::string& token : t) joined += (joined.empty() ? "" : " ") + token;
    kept.push_back(joined);
  }
  return WriteLines(out, kept);
}

}  // namespace amloc
