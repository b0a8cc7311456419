#pragma once
// 2D areal voidage -> 3D porosity (DESIGN section 3). The 2D DEM uses disks standing for spheres
// of the same diameter in a slab one diameter thick; the Darcy model, the permeability law and the
// drag closures need a 3D porosity.
//
//  kawaguchi_1998 (default): n_3D = 1 - (2 / sqrt(pi sqrt(3))) (1 - n_2D)^(3/2)
//      (Kawaguchi, Tanaka & Tsuji 1998, Powder Technology 96). It maps the densest disk packing
//      (hexagonal, n_2D = 1 - pi / (2 sqrt 3) = 0.0931) onto the densest sphere packing
//      (FCC, n_3D = 1 - pi / (3 sqrt 2) = 0.2595) and n_2D = 1 onto n_3D = 1.
//  slab_spheres: n_3D = 1 - (2/3)(1 - n_2D): the spheres' volume in the slab of one diameter
//      (a sphere fills 2/3 of the cylinder of its disk). Hexagonal -> 0.395.
//  none: n_3D = n_2D (for tests).
#include <cmath>

#include "../core/constants.hpp"

namespace sinkhole::coupling {

enum class VoidageConversion { kawaguchi_1998, slab_spheres, none };

inline double porosity_3d_from_2d(double n2d, VoidageConversion c = VoidageConversion::kawaguchi_1998) {
  const double s = 1.0 - n2d;
  switch (c) {
    case VoidageConversion::kawaguchi_1998: {
      const double k = 2.0 / std::sqrt(constants::pi * std::sqrt(3.0));
      return 1.0 - k * (s > 0.0 ? s * std::sqrt(s) : 0.0);
    }
    case VoidageConversion::slab_spheres: return 1.0 - 2.0 / 3.0 * s;
    case VoidageConversion::none: return n2d;
  }
  return n2d;
}

inline const char* name(VoidageConversion c) {
  switch (c) {
    case VoidageConversion::kawaguchi_1998: return "kawaguchi-1998";
    case VoidageConversion::slab_spheres: return "slab-spheres";
    case VoidageConversion::none: return "none";
  }
  return "";
}

}  // namespace sinkhole::coupling
