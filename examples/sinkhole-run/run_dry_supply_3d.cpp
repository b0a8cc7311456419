// Dry scene, 3D, with the supply layer: guo-run4's dry discharge (Sec. 5.4.2's 0.3e-5 m^3/s) from a
// scene file, no Darcy state instantiated.
#include "kinds.hpp"
SINKHOLE_RUN_KIND(run_dry_supply_3d, 3, scene::Gravity, scene::Walls, scene::Supply)
