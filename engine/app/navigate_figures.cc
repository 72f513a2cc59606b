#include "engine/app/navigate_figures.h"

#include <cstdio>
#include <optional>
#include <vector>

#include "engine/io/belief_picture.h"
#include "engine/nav/nav_pictures.h"

namespace amloc {

Status WriteDecisionFigures(const std::string& dir, int index, const NavDecision& d,
                            const Belief& belief, const GridMap& grid_map, const Pose2& truth_grid,
                            const Pose2& estimate, FigureFormat format) {
  char name[32];
  std::snprintf(name, sizeof(name), "/decision_%02d_", index);
  const std::string stem = dir + name;
  BeliefPictureOptions picture;
  picture.truth = truth_grid;
  picture.estimate = estimate;
  Result<Figure> bel = RenderBeliefPicture(belief, grid_map, picture);
  if (!bel.ok()) return bel.error();
  const auto write = [&](const std::string& what, const Figure& figure) {
    return figure.Write(FigureFileName(stem + what, format), format);
  };
  for (const Status& s :
       {write("belief", bel.value()),
        write("pocc", RenderTargetField(d, d.occupancy, false, "P_occ(a): the target is occupied")),
        write("cost", RenderTargetField(d, d.cost, true, "v(a): the cost to reach a")),
        write("entropy", RenderTargetField(d, d.expected_entropy, false, "E_a[H] (nats)")),
        write("objective",
              RenderTargetField(d, d.objective, true, "E_a[H] + α·v(a), minimised"))}) {
    if (!s.ok()) return s;
  }
  return {};
}

Status WritePathFigure(const std::string& dir, const GridMap& grid_map,
                       const NavigateRecords& records, double success_mass, FigureFormat format) {
  std::optional<std::size_t> localized_from;
  const std::vector<double>& mass = records.mass_near_truth();
  for (std::size_t i = 0; i < mass.size() && !localized_from; ++i) {
    if (mass[i] >= success_mass) localized_from = i;
  }
  return RenderPathOnMap(grid_map, records.truth_path(), records.estimate_path(), localized_from,
                         records.targets())
      .Write(FigureFileName(dir + "/path", format), format);
}

}  // namespace amloc
