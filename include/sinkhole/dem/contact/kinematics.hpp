#pragma once
// The state of one contact as every law part sees it (grain-grain or grain-wall), and the
// energy tally the laws fill when energy bookkeeping is on.
#include <cmath>

#include "../spin.hpp"

// Hot contact-law functions are forced inline into the contact loop.
#if defined(__GNUC__)
#define SINKHOLE_DEM_INLINE inline __attribute__((always_inline))
#else
#define SINKHOLE_DEM_INLINE inline
#endif

// A loop the compiler is to vectorize (iterations independent): OpenMP simd when built with
// OpenMP, else GCC's ivdep.
#if defined(_OPENMP)
#define SINKHOLE_DEM_OMP_SIMD _Pragma("omp simd")
#elif defined(__GNUC__)
#define SINKHOLE_DEM_OMP_SIMD _Pragma("GCC ivdep")
#else
#define SINKHOLE_DEM_OMP_SIMD
#endif

namespace sinkhole::dem {

/// Geometry and relative motion at a contact between grain i and partner j (a grain or a
/// wall; a wall has infinite mass and radius, zero velocity and spin).
template <int Dim>
struct ContactKinematics {
  Vec<Dim> n;          // unit normal, from j towards i (the direction of the repulsive force on i)
  double overlap;      // delta = r_i + r_j - distance (> 0 in contact)
  double r_eff;        // R* = r_i r_j / (r_i + r_j) (r_i for a flat wall)
  double m_eff;        // m* = m_i m_j / (m_i + m_j) (m_i for a wall)
  double lever_i;      // distance from centre i to the contact point used for torques (r_i)
  double lever_j;      // the same for j (r_j; 0 for a wall)
  double inv_mass_i;   // for the rolling inertia
  double inv_mass_j;
  Vec<Dim> vt;         // tangential relative velocity of i w.r.t. j at the contact point
  double vn;           // normal relative velocity (v_rel . n; negative while approaching)
  Spin<Dim> w_rel;     // spin_i - spin_j (rolling laws use its rolling part)
};

/// Contact kinematics of grain i with a grain j whose centre is at x_i - d (|d|^2 = d2 <
/// (r_i + r_j)^2), moving with vj, wj (what the contact loops of System fill; r_eff and w_rel
/// only when the law reads them). False when both grains are fixed.
template <bool EffectiveRadius, bool Rolling, int Dim>
SINKHOLE_DEM_INLINE bool grain_pair_kinematics(ContactKinematics<Dim>& k, const Vec<Dim>& d, double d2, double ri,
                                               double rj, double imi, double imj, const Vec<Dim>& vi,
                                               const Vec<Dim>& vj, const Spin<Dim>& wi, const Spin<Dim>& wj) {
  const double imsum = imi + imj;
  if (imsum == 0.0) return false;
  const double rs = ri + rj;
  const double dist = std::sqrt(d2);
  if (dist > 0.0) k.n = d * (1.0 / dist);
  else k.n = Vec<Dim>::UnitX();
  k.overlap = rs - dist;
  if constexpr (EffectiveRadius) k.r_eff = ri * rj / rs;
  k.m_eff = 1.0 / imsum;
  k.lever_i = ri;
  k.lever_j = rj;
  k.inv_mass_i = imi;
  k.inv_mass_j = imj;
  const Vec<Dim> vrel = (vi - vj) - spin_cross(Spin<Dim>(ri * wi + rj * wj), k.n);
  k.vn = vrel.dot(k.n);
  k.vt = vrel - k.vn * k.n;
  if constexpr (Rolling) k.w_rel = wi - wj;
  return true;
}

/// Energies of one force evaluation (elastic: stored now; dissipated: during this step, J).
struct EnergyTally {
  double elastic_normal = 0.0;
  double elastic_tangential = 0.0;
  double elastic_rolling = 0.0;
  double dissipated_viscous = 0.0;   // normal + tangential (+ rolling) viscous dashpots
  double dissipated_friction = 0.0;  // Coulomb sliding (and rolling slip)
  EnergyTally& operator+=(const EnergyTally& o) {
    elastic_normal += o.elastic_normal;
    elastic_tangential += o.elastic_tangential;
    elastic_rolling += o.elastic_rolling;
    dissipated_viscous += o.dissipated_viscous;
    dissipated_friction += o.dissipated_friction;
    return *this;
  }
};

/// The viscous (dashpot) parts of one contact's force and torque, reported by the law parts
/// when energy is tracked: System books their work with the synchronised velocities (velocity
/// Verlet: the trapezoid rule on the drift, exact like the effects' work), not with the
/// half-step velocities the dashpot sees (that would be off by about gamma dt / 2).
template <int Dim>
struct DashpotForce {
  double normal = 0.0;                      // along n, on i
  Vec<Dim> tangential = Vec<Dim>::Zero();   // on i, at the contact point, while sticking
  Vec<Dim> slip = Vec<Dim>::Zero();         // the same while sliding: booked as Coulomb loss
  Spin<Dim> rolling = zero_spin<Dim>();     // rolling-dashpot torque on i (j gets -rolling)
};

/// A contact's viscous force on i and torques on i and j, split into what is booked as
/// dashpot loss and what is booked as Coulomb loss (the tangential dashpot while sliding).
template <int Dim>
struct ContactDashpot {
  Vec<Dim> force_i = Vec<Dim>::Zero();
  Spin<Dim> torque_i = zero_spin<Dim>();
  Spin<Dim> torque_j = zero_spin<Dim>();
  Vec<Dim> slip_force_i = Vec<Dim>::Zero();
  Spin<Dim> slip_torque_i = zero_spin<Dim>();
  Spin<Dim> slip_torque_j = zero_spin<Dim>();
};

/// Empty history for law parts that keep none.
struct NoHistory {
  friend constexpr bool operator==(const NoHistory&, const NoHistory&) = default;
};

}  // namespace sinkhole::dem
