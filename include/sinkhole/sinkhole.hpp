#pragma once
// Umbrella header: the whole engine. Prefer the folder umbrellas (sinkhole/analytical.hpp,
// sinkhole/dem.hpp, ...) in your own translation units to keep compile times short: the
// hot-kernel umbrellas (dem, darcy, coupling, io) do not include Boost.Units or toml11
// (tests/core/header_hygiene.cmake checks it); analytical.hpp and core.hpp bring Boost.Units,
// scene/ brings toml11.
#include "analytical.hpp"
#include "core.hpp"
#include "coupling.hpp"
#include "darcy.hpp"
#include "dem.hpp"
#include "dem/packing.hpp"
#include "io.hpp"
#include "scene.hpp"
