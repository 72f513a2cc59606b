#include "engine/app/model_export.h"

#include <vector>

#include "engine/io/atomic_file.h"
#include "engine/io/directory.h"
#include "engine/io/npy.h"

namespace amloc {
namespace {

// Writes the tables as one plain array, one sensor after another, offsets applied.
template <typename Bin>
Status WritePerSensorTables(const std::string& path, const RangeTableSet& set) {
  const GridGeometry& g = set.geometry;
  const std::size_t sensors = set.beam_table.size();
  std::vector<Bin> out(sensors * g.cells());
  std::size_t at = 0;
  for (std::size_t k = 0; k < sensors; ++k) {
    for (int it = 0; it < g.ntheta(); ++it) {
      for (int iy = 0; iy < g.ny(); ++iy) {
        for (int ix = 0; ix < g.nx(); ++ix) {
          out[at++] = static_cast<Bin>(set.ExpectedBin(static_cast<int>(k), it, iy, ix));
        }
      }
    }
  }
  return WriteNpy(path, out.data(),
                  {static_cast<std::int64_t>(sensors), g.ntheta(), g.ny(), g.nx()});
}

nlohmann::json PoseJson(const Pose2& p) {
  return {{"x_m", p.x}, {"y_m", p.y}, {"theta_rad", p.theta}};
}

}  // namespace

Result<nlohmann::json> ExportSensorModel(const GridMap& grid_map, const SensorModel& model,
                                         const std::string& map_file, const std::string& out_dir) {
  Status made = EnsureDirectory(out_dir, "out_dir");
  if (!made.ok()) return made.error();
  const RangeTableSet& set = *model.tables;
  const GridGeometry& g = set.geometry;
  const bool shared = set.tables.size() == 1;
  const bool wide = set.tables.front().wide();
  const std::string d_path = out_dir + "/D.npy";
  Status written;
  if (shared) {
    const std::vector<std::int64_t> shape{g.ntheta(), g.ny(), g.nx()};
    written = wide ? WriteNpyRows(d_path, set.tables[0].bins16.data(), shape, g.row_stride())
                   : WriteNpyRows(d_path, set.tables[0].bins8.data(), shape, g.row_stride());
  } else {
    written = wide ? WritePerSensorTables<std::uint16_t>(d_path, set)
                   : WritePerSensorTables<std::uint8_t>(d_path, set);
  }
  if (!written.ok()) return written.error();

  const LikelihoodTable& m = model.likelihood;
  std::vector<float> probabilities(m.probabilities().begin(), m.probabilities().end());
  written = WriteNpy(out_dir + "/M.npy", probabilities.data(), {m.num_bins(), m.num_bins()});
  if (!written.ok()) return written.error();

  const RangeBinning& bins = model.rig.binning;
  nlohmann::json edges = nlohmann::json::array();
  for (int k = 0; k < bins.num_bins(); ++k) edges.push_back(bins.BinLowerEdge(k));
  nlohmann::json sensors = nlohmann::json::array();
  for (std::size_t k = 0; k < model.rig.beams.size(); ++k) {
    sensors.push_back({{"index", k},
                       {"mount", PoseJson(model.rig.beams[k].mount)},
                       {"cone_width_rad", model.rig.beams[k].cone_width},
                       {"table", set.beam_table[k]},
                       {"offset_bins", set.beam_offset[k]}});
  }
  const BeamModelParams& p = m.params();
  nlohmann::json json = {
      {"map", map_file},
      {"grid",
       {{"origin_x_m", g.origin_x()},
        {"origin_y_m", g.origin_y()},
        {"xy_res_m", g.xy_res()},
        {"nx", g.nx()},
        {"ny", g.ny()},
        {"ntheta", g.ntheta()},
        {"theta_res_rad", g.theta_res()},
        {"theta_convention", "bin k is centred on k*2*pi/ntheta"},
        {"map_to_world", PoseJson(grid_map.map_to_world)}}},
      {"sensor", SensorKindName(model.rig.kind)},
      {"D",
       {{"file", "D.npy"},
        {"dtype", wide ? "uint16" : "uint8"},
        {"layout", shared ? "theta,y,x; sensor k reads D[(theta + o_k) mod ntheta][y][x]"
                          : "sensor,theta,y,x; offsets applied"},
        {"non_free_cells", "bin 0 (no belief there)"}}},
      {"M",
       {{"file", "M.npy"},
        {"dtype", "float32"},
        {"layout", "M[s][d] = P(s | d), columns sum to 1"}}},
      {"range_bins",
       {{"count", bins.num_bins()},
        {"bin_width_m", bins.bin_width},
        {"max_range_m", bins.max_range},
        {"lower_edges_m", edges},
        {"max_bin", bins.max_bin()},
        {"max_bin_meaning", "no obstacle within max_range / a max-range reading"}}},
      {"sensor_offsets_bins", set.beam_offset},
      {"sensors", sensors},
      {"beam_model",
       {{"hit_sigma_m", p.hit_sigma},
        {"short_lambda_per_m", p.short_lambda},
        {"weight_hit", p.weight_hit},
        {"weight_short", p.weight_short},
        {"weight_max", p.weight_max},
        {"weight_random", p.weight_random}}}};
  written = WriteTextFileAtomically(out_dir + "/model.json", json.dump(2) + "\n");
  if (!written.ok()) return written.error();
  return json;
}

}  // namespace amloc
