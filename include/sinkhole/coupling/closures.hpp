#pragma once
// Drag closures as types (the template parameter of DarcyCoupling). Two families:
//
//  * velocity closures wrap analytical/drag.hpp: f = c(d, n, |u_r|) u_r with u_r = q/n - v_p the
//    interstitial relative velocity (DESIGN section 5, Eq. 2.6). Stokes (Eq. 2.7), White
//    (Eqs. 2.8–2.9), ErgunWenYu (Eqs. 5.3–5.6 with ERRATA E11, smoothed at n = 0.8 by a C1
//    smoothstep of half-width 0.02), Gidaspow (1994) and DiFelice (Eqs. 2.14–2.16, E12). Each is
//    finite at u_r = 0, where the force is exactly 0 (ERRATA E13: C_d |u_r| is evaluated, never C_d).
//  * DarcyConsistent: the seepage force of the cell, gamma_w i V_cell (i = -grad(phi), the total
//    head's gradient), shared by the grains whose centre lies in the cell in proportion to their
//    volume: f_p = gamma_w i V_cell V_p / sum_cell V_p, so that the drag summed over the grains
//    equals the seepage force of the cells exactly (at the exchange; grains that move into an empty
//    cell between exchanges get gamma_w i V_p / (1 - n)). It does NOT depend on the grain
//    velocity: it is the quasi-static force of Darcy flow through a bed at rest (the fluid does not
//    damp grain motion with this closure), unless DarcyCouplingSettings::relative_flux writes it on
//    the flux relative to the grain, gamma_w share V_p (i - n v_p / k(n)). In 2D the cell force is gamma_w i V_p / (1 - n_3D) per
//    grain (a disk stands for its sphere in a slab; n_3D from the voidage conversion).
//
// A velocity closure is the drag only (as Eq. 5.3 of the thesis); DarcyCouplingSettings::
// pressure_gradient_force adds the dynamic pressure-gradient force V_p gamma_w i (Zhu et al. 2007,
// "model A"), which the thesis omits. Buoyancy (Eq. 5.2) is always added explicitly and separately.
#include "../analytical/drag.hpp"

namespace sinkhole::coupling {

using DragLaw = analytical::drag::Closure;

/// A closure f = c(d, n, |u_r|) u_r from analytical/drag.hpp, chosen at compile time.
template <DragLaw C>
struct VelocityDrag {
  static constexpr bool darcy_consistent = false;
  static constexpr DragLaw law = C;
  static const char* name() { return analytical::drag::name(C); }
  /// Drag coefficient c (N s/m): d grain diameter (m), n porosity, speed |u_r| (m/s),
  /// rho water density, mu viscosity.
  double coefficient(double d, double n, double speed, double rho, double mu) const noexcept {
    return analytical::drag::coefficient<C>(d, n, speed, rho, mu);
  }
};

using Stokes = VelocityDrag<DragLaw::stokes>;
using White = VelocityDrag<DragLaw::white>;
using ErgunWenYu = VelocityDrag<DragLaw::ergun_wen_yu>;
using Gidaspow = VelocityDrag<DragLaw::gidaspow>;
using DiFelice = VelocityDrag<DragLaw::di_felice>;

/// The Darcy-consistent seepage-force closure (see the header note).
struct DarcyConsistent {
  static constexpr bool darcy_consistent = true;
  static const char* name() { return "darcy-consistent"; }
};

template <class C>
concept DragClosure = requires { { C::darcy_consistent } -> std::convertible_to<bool>; C::name(); };

}  // namespace sinkhole::coupling
