#pragma once
// Umbrella for darcy/: the porous-flow grid (Eq. 5.1, Appendix B, Eq. 7.14-7.16) on
// Cartesian<2>, Cartesian<3>, Polar and Axisymmetric coordinates. See docs/darcy.md.
#include "core/coordinates.hpp"
#include "darcy/boundary.hpp"
#include "darcy/explicit.hpp"
#include "darcy/fields.hpp"
#include "darcy/flow.hpp"
#include "darcy/forchheimer.hpp"
#include "darcy/grid.hpp"
#include "darcy/linear_solve.hpp"
#include "darcy/multigrid.hpp"
#include "darcy/permeability.hpp"
#include "darcy/stencil.hpp"
#include "darcy/velocity.hpp"
