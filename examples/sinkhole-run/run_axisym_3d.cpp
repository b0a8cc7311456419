// Coupled scene, 3D, axisymmetric water (orifice-crown-axisym): the (r, z) grid about a circular
// floor orifice's axis, over a DEM wedge (box.wedge) or a whole box; supply layer.
#include "kinds.hpp"
SINKHOLE_RUN_KIND_ON(run_axisym_3d, 3, Axisymmetric, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy,
                     scene::Supply)
