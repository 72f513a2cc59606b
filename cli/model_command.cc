#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "engine/app/model_export.h"
#include "engine/world/world.h"

namespace amloc::cli {
namespace {

struct ModelArgs {
  WorldOptions world;
  CommonOptions raw;
  std::string log;
  std::string out;
};

int RunModelCommand(ModelArgs& args) {
  Result<std::shared_ptr<const OccupancyMap>> map = LoadWorldMap(args.world);
  if (!map.ok()) return ReportError(map.error());
  Result<std::shared_ptr<const GridMap>> grid = BuildWorldGrid(map.value(), args.world);
  if (!grid.ok()) return ReportError(grid.error());
  Result<SensorRig> rig = RigOfOptions(args.world, args.log);
  if (!rig.ok()) return ReportError(rig.error());
  const SensorModel model = BuildSensorModel(*grid.value(), rig.value(), args.world.beam_model);
  Result<nlohmann::json> json =
      ExportSensorModel(*grid.value(), model, args.world.map_path, args.out);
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
  AddCommonOptions(*command, args->world, args->raw);
  command->add_option("--log", args->log, "Take the laser's beam angles from this log's first scan")
      ->check(CLI::ExistingFile);
  command->add_option("--out", args->out, "Output directory")->required();
  return RunWhenChosen(command, args, RunModelCommand);
}

}  // namespace amloc::cli
