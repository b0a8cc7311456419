// Coupled scene, 2D: supply layer and a falling water level (Eqs. 3.6/4.8).
#include "kinds.hpp"
SINKHOLE_RUN_KIND(run_level_2d, 2, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy,
                  scene::Supply, scene::WaterLevel)
