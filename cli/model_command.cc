#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "engine/app/model_export.h"
#include "engine/log/log_reader.h"
#include "engine/map/map_loader.h"

namespace amloc::cli {
namespace {

struct ModelArgs {
  LocalizeOptions options;
  CommonOptions raw;
  std::string log;
  std::string out;
};

// Returns the laser geometry from the log's first laser scan, or a 180-beam,
// 1°-spaced laser starting at −90° when no log is given.
Result<LaserRecord> LaserGeometry(const std::string& log) {
  LaserRecord record;
  record.start_angle = -3.14159265358979323846 / 2;
  record.angular_resolution = 3.14159265358979323846 / 180;
  record.ranges.assign(180, 0.0);
  if (log.empty()) return record;
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(log);
  if (!reader.ok()) return reader.error();
  while (true) {
    Result<std::optional<LogRecord>> next = reader.value()->Next();
    if (!next.ok()) continue;
    if (!next.value()) break;
    if (const auto* laser = std::get_if<LaserRecord>(&*next.value())) return *laser;
  }
  if (!reader.value()->source_status().ok()) return reader.value()->source_status().error();
  return MakeError(log, 0, "", "no laser scan in the log");
}

int RunModelCommand(ModelArgs& args) {
  Status resolved = Resolve(args.raw, args.options);
  if (!resolved.ok()) return ReportError(resolved.error());
  Result<OccupancyMap> map = LoadMap(args.options.map_path);
  if (!map.ok()) return ReportError(map.error());
  Result<GridMap> grid = BuildGridMap(std::make_shared<OccupancyMap>(std::move(map).value()),
                                      args.options.xy_res, args.options.angles);
  if (!grid.ok()) return ReportError(grid.error());
  SensorRig rig;
  if (args.options.sensor == SensorKind::kSonar) {
    rig = MakeSonarRing(args.options.sonar);
  } else {
    Result<LaserRecord> laser = LaserGeometry(args.log);
    if (!laser.ok()) return ReportError(laser.error());
    Result<SensorRig> laser_rig = LaserRigFromRecord(laser.value(), args.options.laser);
    if (!laser_rig.ok()) return ReportError(laser_rig.error());
    rig = laser_rig.value();
  }
  const SensorModel model = BuildSensorModel(grid.value(), rig, args.options.beam_model);
  Result<nlohmann::json> json =
      ExportSensorModel(grid.value(), model, args.options.map_path, args.out);
  if (!json.ok()) return ReportError(json.error());
  std::printf("wrote %s/D.npy (%zu table(s), %s), M.npy (%d x %d), model.json\n", args.out.c_str(),
              model.tables->tables.size(), json.value()["D"]["dtype"].get<std::string>().c_str(),
              model.likelihood.num_bins(), model.likelihood.num_bins());
  return 0;
}

}  // namespace

CommandRunner AddModelCommand(CLI::App& app) {
  auto args = std::make_shared<ModelArgs>();
  CLI::App* command = app.add_subcommand(
      "model", "Export the sensor model: expected ranges D, likelihoods M, geometry");
  AddCommonOptions(*command, args->options, args->raw);
  command->add_option("--log", args->log, "Take the laser's beam angles from this log's first scan")
      ->check(CLI::ExistingFile);
  command->add_option("--out", args->out, "Output directory")->required();
  return [args, command]() -> int {
    if (!*command) return -1;
    return RunModelCommand(*args);
  };
}

}  // namespace amloc::cli
