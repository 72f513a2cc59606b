#include "tests/fuzz/fuzz_targets.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <variant>

#include "engine/common/status.h"
#include "engine/io/belief_io.h"
#include "engine/io/npy.h"
#include "engine/log/log_reader.h"
#include "engine/map/image_reader.h"
#include "engine/map/map_loader.h"
#include "engine/sim/robot_commands.h"
#include "engine/sim/robot_simulator.h"

namespace amloc::fuzz {
namespace {

namespace fs = std::filesystem;

// Aborts with `what` when `condition` is false: a broken promise is a finding.
void Check(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz check failed: %s\n", what);
  std::abort();
}

// Checks that a parser's error says where it is: a file (and, when asked, a field).
void CheckLocated(const Error& error, bool needs_field) {
  Check(!error.file.empty(), "error names no file");
  Check(!error.message.empty(), "error has no message");
  if (needs_field) Check(!error.field.empty(), "error names no field");
  Check(error.line >= 0, "error line is negative");
}

// A scratch folder for this process, removed at exit.
const fs::path& ScratchDir() {
  static const fs::path dir = [] {
    std::string templ = (fs::temp_directory_path() / "amloc_fuzz_XXXXXX").string();
    Check(::mkdtemp(templ.data()) != nullptr, "cannot create a scratch folder");
    return fs::path(templ);
  }();
  // Registered once `dir` is built, so it runs before `dir` is destroyed (exit
  // handlers run in reverse order of registration).
  static const bool removed_at_exit = std::atexit([] {
                                        std::error_code ignored;
                                        fs::remove_all(dir, ignored);
                                      }) == 0;
  (void)removed_at_exit;
  return dir;
}

// Writes `bytes` to `name` in the scratch folder and returns its path.
std::string WriteScratch(const std::string& name, std::string_view bytes) {
  const std::string path = (ScratchDir() / name).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  Check(f != nullptr, "cannot write a scratch file");
  if (!bytes.empty())
    Check(std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size(), "short write");
  Check(std::fclose(f) == 0, "cannot close a scratch file");
  return path;
}

std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return std::string_view(reinterpret_cast<const char*>(data), size);
}

// Splits a two-file input at the first kSplit; the second part is empty without one.
std::pair<std::string_view, std::string_view> SplitInput(std::string_view input) {
  const std::size_t at = input.find(kSplit);
  if (at == std::string_view::npos) return {input, std::string_view()};
  return {input.substr(0, at), input.substr(at + kSplit.size())};
}

void CheckMap(const Result<OccupancyMap>& map) {
  if (!map.ok()) {
    CheckLocated(map.error(), /*needs_field=*/false);
    return;
  }
  const OccupancyMap& m = map.value();
  Check(m.width > 0 && m.height > 0, "map without cells");
  Check(m.cells.size() == static_cast<std::size_t>(m.width) * m.height, "map cells != w*h");
  Check(std::isfinite(m.resolution) && m.resolution > 0, "map resolution not positive");
  Check(std::isfinite(m.origin_x) && std::isfinite(m.origin_y) && std::isfinite(m.origin_yaw),
        "map origin not finite");
}

bool FinitePose(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

// Checks a record's promises: finite poses and geometry, one pose per sonar.
void CheckRecord(const LogRecord& record) {
  if (const auto* odom = std::get_if<OdometryRecord>(&record)) {
    Check(FinitePose(odom->odom), "odometry pose not finite");
  } else if (const auto* laser = std::get_if<LaserRecord>(&record)) {
    Check(FinitePose(laser->laser_odom) && FinitePose(laser->robot_odom), "laser pose not finite");
    Check(std::isfinite(laser->start_angle) && std::isfinite(laser->angular_resolution),
          "laser geometry not finite");
    Check(laser->ranges.size() <= static_cast<std::size_t>(100000), "too many ranges");
  } else if (const auto* sonar = std::get_if<SonarRecord>(&record)) {
    Check(sonar->ranges.size() == sonar->sensor_poses.size(), "sonar ranges != poses");
    for (const Pose2& p : sonar->sensor_poses) Check(FinitePose(p), "sonar pose not finite");
  } else if (const auto* truth = std::get_if<TruePoseRecord>(&record)) {
    Check(FinitePose(truth->truth) && FinitePose(truth->odom), "true pose not finite");
  }
}

// Feeds every line of `input` to ParseLogLine in `format`.
void ParseLines(std::string_view input, LogFormat format) {
  const std::string source = "fuzz.log";
  LogStats stats;
  int line_number = 0;
  std::size_t begin = 0;
  while (begin <= input.size()) {
    std::size_t end = input.find('\n', begin);
    if (end == std::string_view::npos) end = input.size();
    const std::string line(input.substr(begin, end - begin));
    ++line_number;
    Result<std::optional<LogRecord>> parsed =
        ParseLogLine(line, format, source, line_number, stats);
    if (!parsed.ok()) {
      CheckLocated(parsed.error(), /*needs_field=*/true);
      Check(parsed.error().file == source, "error names another file");
      Check(parsed.error().line == line_number, "error names another line");
    } else if (parsed.value()) {
      CheckRecord(*parsed.value());
    }
    begin = end + 1;
  }
}

template <typename T>
void CheckNpy(const Result<NpyArray<T>>& array) {
  if (!array.ok()) {
    CheckLocated(array.error(), /*needs_field=*/false);
    return;
  }
  std::size_t n = 1;
  for (std::int64_t d : array.value().shape) {
    Check(d >= 0, "negative dimension");
    n *= static_cast<std::size_t>(d);
  }
  Check(array.value().data.size() == n, "npy data size != shape");
}

// A small walled room for the robot-command target.
std::shared_ptr<const OccupancyMap> RoomMap() {
  static const std::shared_ptr<const OccupancyMap> map = [] {
    auto m = std::make_shared<OccupancyMap>();
    m->width = m->height = 40;
    m->resolution = 0.1;
    m->cells.assign(40 * 40, CellState::kFree);
    for (int i = 0; i < 40; ++i) {
      m->cells[i] = m->cells[39 * 40 + i] = CellState::kOccupied;
      m->cells[i * 40] = m->cells[i * 40 + 39] = CellState::kOccupied;
    }
    m->source = "room";
    return m;
  }();
  return map;
}

}  // namespace

int FuzzMapYaml(const std::uint8_t* data, std::size_t size) {
  const auto [yaml, image] = SplitInput(AsText(data, size));
  // The image field may name any file; keep it inside the scratch folder (and out
  // of /dev, where a read may never end).
  if (yaml.find('/') != std::string_view::npos) return 0;
  WriteScratch("map.img", image);
  CheckMap(LoadRosMap(WriteScratch("map.yaml", yaml)));
  return 0;
}

int FuzzImage(const std::uint8_t* data, std::size_t size) {
  Result<Image> image = ReadImage(WriteScratch("image", AsText(data, size)));
  if (!image.ok()) {
    CheckLocated(image.error(), /*needs_field=*/false);
    return 0;
  }
  const Image& i = image.value();
  Check(i.width > 0 && i.height > 0 && i.channels >= 1 && i.channels <= 4, "bad image layout");
  Check(i.pixels.size() == static_cast<std::size_t>(i.width) * i.height * i.channels,
        "image pixels != w*h*channels");
  return 0;
}

int FuzzWeanMap(const std::uint8_t* data, std::size_t size) {
  CheckMap(LoadWeanMap(WriteScratch("map.dat", AsText(data, size))));
  return 0;
}

int FuzzCarmenLine(const std::uint8_t* data, std::size_t size) {
  ParseLines(AsText(data, size), LogFormat::kCarmen);
  return 0;
}

int FuzzWeanLine(const std::uint8_t* data, std::size_t size) {
  ParseLines(AsText(data, size), LogFormat::kWean);
  return 0;
}

int FuzzLogFile(const std::uint8_t* data, std::size_t size) {
  const std::string path = WriteScratch("fuzz.log", AsText(data, size));
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(path);
  if (!reader.ok()) {
    CheckLocated(reader.error(), /*needs_field=*/false);
    return 0;
  }
  std::int64_t errors = 0, records = 0;
  while (true) {
    Result<std::optional<LogRecord>> next = reader.value()->Next();
    if (!next.ok()) {
      ++errors;
      CheckLocated(next.error(), /*needs_field=*/true);
      Check(next.error().file == path, "error names another file");
      Check(next.error().line >= 1, "error names no line");
      continue;
    }
    if (!next.value()) break;
    ++records;
    CheckRecord(*next.value());
  }
  const LogStats& stats = reader.value()->stats();
  Check(stats.malformed == errors && stats.records == records, "log counts disagree");
  return 0;
}

int FuzzNpy(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(AsText(data, size));
  Result<NpyHeaderInfo> header = ParseNpyHeader(bytes, "fuzz.npy");
  if (header.ok()) {
    Check(header.value().data_offset <= bytes.size(), "header runs past the bytes");
  } else {
    CheckLocated(header.error(), /*needs_field=*/true);
  }
  const std::string path = WriteScratch("fuzz.npy", bytes);
  CheckNpy(ReadNpyFloat32(path));
  CheckNpy(ReadNpyUint8(path));
  CheckNpy(ReadNpyUint16(path));
  return 0;
}

int FuzzBelief(const std::uint8_t* data, std::size_t size) {
  const auto [json, npy] = SplitInput(AsText(data, size));
  WriteScratch("b.json", json);
  Result<LoadedBelief> belief = LoadBelief(WriteScratch("b.npy", npy));
  if (!belief.ok()) {
    CheckLocated(belief.error(), /*needs_field=*/false);
    return 0;
  }
  const Belief& b = belief.value().belief;
  Check(b.geometry().cells() > 0, "empty belief");
  for (int it = 0; it < b.geometry().ntheta(); ++it) {
    for (int iy = 0; iy < b.geometry().ny(); ++iy) {
      for (int ix = 0; ix < b.geometry().nx(); ++ix) {
        const float v = b.At(it, iy, ix);
        Check(std::isfinite(v) && v >= 0, "belief value not finite and non-negative");
      }
    }
  }
  return 0;
}

int FuzzRobotCommand(const std::uint8_t* data, std::size_t size) {
  SimConfig config;
  config.start = Pose2{2.0, 2.0, 0.0};
  Result<std::unique_ptr<RobotSimulator>> sim = RobotSimulator::Create(RoomMap(), config);
  Check(sim.ok(), "cannot create the simulator");
  std::vector<std::string> lines;
  const std::string_view input = AsText(data, size);
  std::size_t begin = 0;
  int commands = 0;
  while (begin <= input.size() && commands < 64) {
    std::size_t end = input.find('\n', begin);
    if (end == std::string_view::npos) end = input.size();
    Result<RobotCommand> command = ParseRobotCommand(std::string(input.substr(begin, end - begin)));
    begin = end + 1;
    ++commands;
    if (!command.ok()) {
      Check(!command.error().field.empty() && !command.error().message.empty(),
            "command error names no field");
      continue;
    }
    const Result<std::string> reply = ApplyRobotCommand(command.value(), *sim.value());
    Check(!reply.ok() || reply.value().empty() || reply.value()[0] == '#',
          "reply is not a comment line");
    for (int step = 0; step < 4; ++step) sim.value()->Step(lines);
    lines.clear();
    Check(FinitePose(sim.value()->truth()) && FinitePose(sim.value()->odom()),
          "simulated pose not finite");
  }
  return 0;
}

const std::vector<FuzzTarget>& AllFuzzTargets() {
  static const std::vector<FuzzTarget> targets = {
      {"map_yaml", FuzzMapYaml},
      {"image", FuzzImage},
      {"wean_map", FuzzWeanMap},
      {"carmen_line", FuzzCarmenLine},
      {"wean_line", FuzzWeanLine},
      {"log_file", FuzzLogFile},
      {"npy", FuzzNpy},
      {"belief", FuzzBelief},
      {"robot_command", FuzzRobotCommand},
  };
  return targets;
}

}  // namespace amloc::fuzz
