#pragma once
// Umbrella for dem/: grains, contact laws, walls and the pipe, neighbour search, the System.
#include "dem/contact/law.hpp"
#include "dem/domain.hpp"
#include "dem/effects.hpp"
#include "dem/energy.hpp"
#include "dem/erosion.hpp"
#include "dem/neighbor/cell_list.hpp"
#include "dem/particles.hpp"
#include "dem/spin.hpp"
#include "dem/system.hpp"
#include "dem/timestep.hpp"
#include "dem/walls/wall.hpp"
#include "dem/walls/wall_set.hpp"
