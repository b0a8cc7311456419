#pragma once
// Umbrella header: the whole engine. Prefer the folder umbrellas (sinkhole/analytical.hpp,
// sinkhole/dem.hpp, ...) in your own translation units to keep compile times short.
#include "core.hpp"
