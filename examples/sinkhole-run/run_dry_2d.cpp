// Dry scene, 2D: gravity and walls only (no Darcy state is instantiated).
#include "kinds.hpp"
SINKHOLE_RUN_KIND(run_dry_2d, 2, scene::Gravity, scene::Walls)
