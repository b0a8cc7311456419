#pragma once
// Linear normal spring (PFC linear model, Ch. 5 Table 5.1: kn = 1e8 N/m) with an optional
// viscous dashpot: F_n = kn delta - c vn (force on i along n; vn < 0 while approaching).
// As LAMMPS gran/hooke/history, the force is not clipped at zero when the dashpot pulls during
// unloading (that keeps the restitution exactly the set value); set `clip_tensile` to clip it.
#include <cmath>

#include "kinematics.hpp"
#include "viscous_damping.hpp"

namespace sinkhole::dem {

/// Velocity Verlet's error at the edges of a linear contact, removed. The spring force jumps in
/// slope where a contact starts or ends (delta = 0); inside a step that straddles that point
/// the scheme gains or loses up to ~ (kn dt^2 / m*) of the collision's energy (2.4e-3 of a
/// head-on pair's at the default step), a loss at the start and a gain at the end that depend
/// on where the contact point falls inside the step. Leapfrog on a linear spring conserves
/// H = m* u_{n+1/2}^2 / 2 + kn delta_n delta_{n+1} / 2 exactly (delta^+ = max(delta, 0) makes it
/// the free energy outside the contact); asking that the one step across delta = 0 conserves
/// it too fixes the factor g on that step's spring force: with the contact lasting a fraction s
/// of the step (start: s = delta / (-vn dt), delta the overlap after the drift, vn < 0 the
/// normal velocity of that drift; end: s = delta / (vn dt), the next drift leaving the contact),
/// h2 = kn dt^2 / m* and a = s h2 / 2, c = (1 + s) / 2,
///   start: a g^2 - (1 + a) g + c = 0,   end: a g^2 + g - c = 0,
/// i.e. g = 2c / ((1 + a) + sqrt((1 + a)^2 - 4ac)) and g = 2c / (1 + sqrt(1 + 4ac)); g = 1 where
/// a step stops being an edge step (start: s = 1; end: s (1 - g h2) = 1, the next drift just
/// leaving), so the force stays continuous. A head-on pair then keeps
/// its energy to rounding at any step (tests/dem/test_energy.cpp); the law is unchanged as
/// dt -> 0. Our derivation, not the thesis's (PFC and the peers use plain Verlet); docs/dem.md.
/// Branch-free (selects), for the batch kernel; returns 1 when vn = 0 or the step is inside.
SINKHOLE_DEM_INLINE double contact_edge_factor(double overlap, double vn, double dt, double h2) {
  const double moved = vn * dt;                 // < 0 approaching, > 0 separating
  const double step = moved < 0.0 ? -moved : moved;  // not std::abs: a call in the kernel
  const double s = overlap / (step > 0.0 ? step : 1.0);
  const double c = 0.5 * (1.0 + s), a = 0.5 * s * h2;
  const bool start = moved < 0.0;
  const double b = start ? 1.0 + a : 1.0;
  const double disc = start ? b * b - 4.0 * a * c : 1.0 + 4.0 * a * c;
  const double g = 2.0 * c / (b + std::sqrt(disc > 0.0 ? disc : 0.0));
  // the start step: the overlap is less than the drift's approach; the end step: the next
  // drift (this step's kicks added) takes the pair apart
  const double reach = start ? s : s * (1.0 - g * h2);  // < 1 on an edge step
  const bool edge = step > 0.0 && reach < 1.0;
  return edge ? g : 1.0;
}

struct LinearNormal {
  static constexpr bool uses_effective_radius = false;
  double kn = 1.0e8;          // N/m
  ViscousDamping damping{};   // none by default
  bool clip_tensile = false;
  bool edge_correction = true;  // contact_edge_factor on the spring in the first and last step

  /// Stiffness for the time-step estimate and the rolling spring.
  double stiffness_estimate() const { return kn; }
  template <int Dim>
  double stiffness(const ContactKinematics<Dim>&) const { return kn; }

  /// Normal force magnitude on i (positive = repulsive).
  // `dashpot` receives the viscous part (with Track; its work is booked by System).
  template <bool Track, int Dim>
  SINKHOLE_DEM_INLINE double force(const ContactKinematics<Dim>& k, double dt, EnergyTally& e,
                                   double& dashpot) const {
    double fn = kn * k.overlap;
    if (edge_correction) fn *= contact_edge_factor(k.overlap, k.vn, dt, kn * dt * dt * (k.inv_mass_i + k.inv_mass_j));
    if constexpr (Track) e.elastic_normal += 0.5 * kn * k.overlap * k.overlap;
    if (damping.active()) {
      const double c = damping.coefficient(kn, k.m_eff);
      double fd = -c * k.vn;
      if (clip_tensile && fn + fd < 0.0) fd = -fn;
      fn += fd;
      if constexpr (Track) dashpot = fd;
    }
    return fn;
  }
};

}  // namespace sinkhole::dem
