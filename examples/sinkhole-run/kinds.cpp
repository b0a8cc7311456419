#include "kinds.hpp"

namespace sinkhole::run {

scene::RunSummary run_dry_2d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_dry_3d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_dry_supply_3d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_wet_3d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_supply_3d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_supply_ergun_3d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_level_2d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_pipe_polar_2d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_pipe_polar_ergun_2d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_axisym_3d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_level_3d(const scene::Config&, const std::string&, scene::RunOptions);
scene::RunSummary run_axisym_level_3d(const scene::Config&, const std::string&, scene::RunOptions);

const std::vector<Kind>& kinds() {
  static const std::vector<Kind> k{
      {2, {"gravity", "walls"}, run_dry_2d},
      {3, {"gravity", "walls"}, run_dry_3d},
      {3, {"gravity", "walls", "supply"}, run_dry_supply_3d},
      {3, {"gravity", "walls", "darcy", "buoyancy"}, run_wet_3d},
      {3, {"gravity", "walls", "darcy", "buoyancy", "supply"}, run_supply_3d},
      {3, {"gravity", "walls", "darcy", "buoyancy", "supply"}, run_supply_ergun_3d, "cartesian", "ergun-wenyu"},
      {2, {"gravity", "walls", "darcy", "buoyancy", "supply", "water-level"}, run_level_2d},
      {2, {"gravity", "walls", "darcy", "buoyancy", "supply", "water-level"}, run_pipe_polar_2d, "polar"},
      {2, {"gravity", "walls", "darcy", "buoyancy", "supply", "water-level"}, run_pipe_polar_ergun_2d, "polar", "ergun-wenyu"},
      {3, {"gravity", "walls", "darcy", "buoyancy", "supply"}, run_axisym_3d, "axisymmetric"},
      {3, {"gravity", "walls", "darcy", "buoyancy", "supply", "water-level"}, run_level_3d},
      {3, {"gravity", "walls", "darcy", "buoyancy", "supply", "water-level"}, run_axisym_level_3d, "axisymmetric"},
  };
  return k;
}

}  // namespace sinkhole::run
