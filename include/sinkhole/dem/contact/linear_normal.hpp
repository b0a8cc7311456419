#pragma once
// Linear normal spring (PFC linear model, Ch. 5 Table 5.1: kn = 1e8 N/m) with an optional
// viscous dashpot: F_n = kn delta - c vn (force on i along n; vn < 0 while approaching).
// As LAMMPS gran/hooke/history, the force is not clipped at zero when the dashpot pulls during
// unloading (that keeps the restitution exactly the set value); set `clip_tensile` to clip it.
#include <cmath>

#include "kinematics.hpp"
#include "viscous_damping.hpp"

namespace sinkhole::dem {

struct LinearNormal {
  static constexpr bool uses_effective_radius = false;
  double kn = 1.0e8;          // N/m
  ViscousDamping damping{};   // none by default
  bool clip_tensile = false;

  /// Stiffness for the time-step estimate and the rolling spring.
  double stiffness_estimate() const { return kn; }
  template <int Dim>
  double stiffness(const ContactKinematics<Dim>&) const { return kn; }

  /// Normal force magnitude on i (positive = repulsive).
  // `dashpot` receives the viscous part (with Track; its work is booked by System).
  template <bool Track, int Dim>
  SINKHOLE_DEM_INLINE double force(const ContactKinematics<Dim>& k, double, EnergyTally& e,
                                   double& dashpot) const {
    double fn = kn * k.overlap;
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
