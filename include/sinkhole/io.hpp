#pragma once
// Umbrella for io/: checkpoints (versioned, checksummed, atomic), CSV and VTK writers, and the
// LAMMPS data-file reader (packings from LAMMPS or LIGGGHTS).
#include "io/checkpoint.hpp"
#include "io/csv.hpp"
#include "io/lammps_data.hpp"
#include "io/vtk.hpp"
