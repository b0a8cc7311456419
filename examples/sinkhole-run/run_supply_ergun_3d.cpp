// Coupled scene, 3D, supply layer, with the thesis's own drag (Eqs. 5.3-5.6, Ergun / Wen-Yu on
// the relative velocity) in place of the Darcy-consistent seepage force: darcy.closure = "ergun-wenyu".
#include "kinds.hpp"
SINKHOLE_RUN_KIND(run_supply_ergun_3d, 3, scene::Gravity, scene::Walls,
                  scene::DarcyFlow<scene::MultigridCG, coupling::ErgunWenYu>, scene::Buoyancy, scene::Supply)
