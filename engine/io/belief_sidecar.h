// The JSON sidecar that dense and sparse belief files share (belief_io.h,
// sparse_belief_io.h): reading its grid and metadata fields, writing them.
#ifndef AMLOC_ENGINE_IO_BELIEF_SIDECAR_H_
#define AMLOC_ENGINE_IO_BELIEF_SIDECAR_H_

#include <nlohmann/json.hpp>
#include <string>

#include "engine/common/status.h"
#include "engine/grid/grid_geometry.h"
#include "engine/io/belief_io.h"

namespace amloc {

// Returns the JSON object in `sidecar`; `format` must match its "format" field
// where there is one (the error names the field).
Result<nlohmann::json> ReadSidecar(const std::string& sidecar, const std::string& format);

// Returns the grid the sidecar describes (origin_x_m, origin_y_m, xy_res_m, nx,
// ny, ntheta, theta_res_rad; version 1's names without the units are read too),
// refused above `max_cells`; errors name the first field at fault.
Result<GridGeometry> ReadSidecarGeometry(const nlohmann::json& j, const std::string& sidecar,
                                         double max_cells);

// Returns map_to_world, map_file and extra as the sidecar gives them (defaults
// where absent); errors name the field.
Result<BeliefMetadata> ReadSidecarMetadata(const nlohmann::json& j, const std::string& sidecar);

// Returns the fields every belief sidecar holds: format, version, the array's
// file name, dtype, the grid, its frame and angle conventions, and `metadata`.
nlohmann::json SidecarJson(const std::string& format, const std::string& npy_path,
                           const GridGeometry& g, const BeliefMetadata& metadata);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_BELIEF_SIDECAR_H_
