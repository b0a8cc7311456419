// Coupled scene, 3D: supply layer and a falling water level (Eqs. 3.6/4.8) over the Cartesian grid.
#include "kinds.hpp"
SINKHOLE_RUN_KIND(run_level_3d, 3, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy,
                  scene::Supply, scene::WaterLevel)
