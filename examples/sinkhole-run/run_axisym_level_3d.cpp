// Coupled scene, 3D, axisymmetric water with a falling water level (Eqs. 3.6/4.8): the (r, z)
// grid about a circular floor orifice's axis, over a DEM wedge or a whole box; supply layer.
#include "kinds.hpp"
SINKHOLE_RUN_KIND_ON(run_axisym_level_3d, 3, Axisymmetric, scene::Gravity, scene::Walls, scene::DarcyFlow<>,
                     scene::Buoyancy, scene::Supply, scene::WaterLevel)
