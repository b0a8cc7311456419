// Dry scene, 3D: gravity and walls only (no Darcy state is instantiated).
#include "kinds.hpp"
SINKHOLE_RUN_KIND(run_dry_3d, 3, scene::Gravity, scene::Walls)
