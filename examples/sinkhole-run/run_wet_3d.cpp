// Coupled scene, 3D: constant water level, no supply layer.
#include "kinds.hpp"
SINKHOLE_RUN_KIND(run_wet_3d, 3, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy)
