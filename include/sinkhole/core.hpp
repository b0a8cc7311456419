#pragma once
// Umbrella for core/: errors, vectors, constants, unit strings and Boost.Units aliases.
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/unit_string.hpp"
#include "core/units.hpp"
#include "core/vec.hpp"
