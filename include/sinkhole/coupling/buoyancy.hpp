#pragma once
// Buoyancy (Eq. 5.2): f_b = -rho_f g V_p, i.e. rho_f |g| V_p upward for gravity along -vertical.
// Added explicitly because the total head phi = p / gamma_w + z excludes hydrostatics from its
// gradient (DESIGN section 5): -V_p grad p = rho_f g V_p e_up + gamma_w V_p (-grad phi), the first
// term being the buoyancy, the second the seepage part carried by the drag closures. A 2D disk
// carries the buoyancy of its sphere (V_p = 4/3 pi r^3).
#include "../core/constants.hpp"
#include "../core/vec.hpp"

namespace sinkhole::coupling {

/// Buoyancy on a grain of volume v_p (m^3), fully submerged, in water of density rho_f (kg/m^3),
/// gravity g (m/s^2) along -e_{Dim-1}.
template <int Dim>
inline Vec<Dim> buoyancy_force(double v_p, double rho_f = constants::water_density, double g = constants::gravity) {
  Vec<Dim> f = Vec<Dim>::Zero();
  f[Dim - 1] = rho_f * g * v_p;
  return f;
}

}  // namespace sinkhole::coupling
