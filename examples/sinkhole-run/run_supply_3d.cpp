// Coupled scene, 3D: constant water level, supply layer (Fig. 5.2).
#include "kinds.hpp"
SINKHOLE_RUN_KIND(run_supply_3d, 3, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy,
                  scene::Supply)
