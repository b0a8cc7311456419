// Coupled scene, 2D pipe (slot-2d-14T): the Polar grid of Eq. 7.14 around the pipe, supply layer
// and a falling water level.
#include "kinds.hpp"
SINKHOLE_RUN_KIND_ON(run_pipe_polar_2d, 2, Polar, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy,
                     scene::Supply, scene::WaterLevel)
