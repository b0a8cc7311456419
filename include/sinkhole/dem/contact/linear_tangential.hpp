#pragma once
// Linear tangential spring ks with incremental history and a Coulomb slider mu (PFC linear
// model, Ch. 5 Table 5.1: ks = 1e8 N/m, mu = 0.5), optional tangential dashpot; the algorithm of
// LAMMPS gran/hooke/history:
//   xi rotated into the current tangent plane (length kept); xi += vt dt;
//   F_t = -ks xi - c_t vt; if |F_t| > mu F_n: F_t scaled to mu F_n and xi = -(F_t + c_t vt)/ks.
// The history xi (m) lives with the pair in the neighbour list and survives rebuilds.
#include "kinematics.hpp"
#include "tangential_slider.hpp"
#include "viscous_damping.hpp"

namespace sinkhole::dem {

template <int Dim>
struct LinearTangential {
  using History = Vec<Dim>;
  static constexpr bool uses_effective_radius = false;
  double ks = 1.0e8;          // N/m
  double mu = 0.5;            // Coulomb friction coefficient
  ViscousDamping damping{};   // c_t = gamma_t m_eff, or from a restitution with ks

  static History zero_history() { return History::Zero(); }
  double stiffness_estimate() const { return ks; }
  /// Energy left in the spring when the contact opens (booked as Coulomb loss).
  double stored_energy(const History& xi) const { return 0.5 * ks * xi.squaredNorm(); }

  template <bool Track>
  SINKHOLE_DEM_INLINE Vec<Dim> force(const ContactKinematics<Dim>& k, double fn, History& xi, double dt,
                 EnergyTally& e, DashpotForce<Dim>& dashpot) const {
    const double c = damping.active() ? damping.coefficient(ks, k.m_eff) : 0.0;
    return detail::spring_slider<Track>(k, fn, xi, dt, ks, c, mu, e, dashpot);
  }
};

/// No tangential force (frictionless contacts).
template <int Dim>
struct Frictionless {
  using History = NoHistory;
  static constexpr bool uses_effective_radius = false;
  static History zero_history() { return {}; }
  double stiffness_estimate() const { return 0.0; }
  double stored_energy(const History&) const { return 0.0; }
  template <bool Track>
  SINKHOLE_DEM_INLINE Vec<Dim> force(const ContactKinematics<Dim>&, double, History&, double, EnergyTally&,
                                     DashpotForce<Dim>&) const {
    return Vec<Dim>::Zero();
  }
};

}  // namespace sinkhole::dem
