// Coupled scene, 2D pipe (slot-2d-14T) with the thesis's own drag (Sec. 7.3.2: Eqs. 5.3-5.6,
// Ergun / Wen-Yu on the relative velocity): darcy.closure = "ergun-wenyu".
#include "kinds.hpp"
SINKHOLE_RUN_KIND_ON(run_pipe_polar_ergun_2d, 2, Polar, scene::Gravity, scene::Walls,
                     scene::DarcyFlow<scene::MultigridCG, coupling::ErgunWenYu>, scene::Buoyancy, scene::Supply,
                     scene::WaterLevel)
