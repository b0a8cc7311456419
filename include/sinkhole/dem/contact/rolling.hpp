#pragma once
// Rolling resistance, after Ai, Chen, Rotter & Ooi (2011), "Assessment of rolling resistance
// models in discrete element simulations", Powder Technology 206:
//  - NoRolling: none (the thesis's scenes, Table 5.1).
//  - EpsdRolling: their model type C, the elastic-plastic spring-dashpot (EPSD): a rolling
//    spring k_r = 2.25 kn mu_r^2 R*^2 loaded incrementally by the relative rolling rotation,
//    capped at |M| <= mu_r R* F_n (full mobilisation), plus an optional dashpot
//    C_r = 2 eta_r sqrt(I_r k_r) (off once mobilised), I_r = 1/(1/(I_i + m_i r_i^2) + 1/(...)).
//  - ConstantTorqueRolling: their model type A, a constant directional torque
//    M = -mu_r R* F_n w_r / |w_r| (no history; may oscillate at rest).
// The torque returned acts on i; j receives its negative.
#include <cmath>

#include "kinematics.hpp"

namespace sinkhole::dem {

template <int Dim>
struct NoRolling {
  using History = NoHistory;
  static constexpr bool active = false;
  static History zero_history() { return {}; }
};

template <int Dim>
struct EpsdRolling {
  using History = Spin<Dim>;  // the elastic rolling torque
  static constexpr bool active = true;
  double mu_r = 0.0;             // rolling friction coefficient
  double eta_r = 0.0;            // viscous damping ratio of the rolling dashpot
  double stiffness_factor = 2.25;

  static History zero_history() { return zero_spin<Dim>(); }

  template <bool Track>
  SINKHOLE_DEM_INLINE Spin<Dim> torque(const ContactKinematics<Dim>& k, double fn, double kn, History& m, double dt,
                   EnergyTally& e, Spin<Dim>& dashpot) const {
    const Spin<Dim> wr = rolling_part(k.w_rel, k.n);
    const double kr = stiffness_factor * kn * mu_r * mu_r * k.r_eff * k.r_eff;
    if (kr <= 0.0) { m = zero_spin<Dim>(); return m; }
    m = rolling_part(m, k.n);
    m -= kr * dt * wr;
    const double mmax = mu_r * k.r_eff * (fn > 0.0 ? fn : 0.0);
    const double m2 = spin_norm2(m);
    Spin<Dim> md = zero_spin<Dim>();
    if (m2 > mmax * mmax) {
      const double scale = m2 > 0.0 ? mmax / std::sqrt(m2) : 0.0;
      if constexpr (Track) {
        // as the tangential slider: trapezoidal spring work minus the stored-energy change,
        // in terms of the spring rotation theta = -M / k_r
        const Spin<Dim> dth = dt * wr;
        const Spin<Dim> th_old = (-1.0 / kr) * m - dth;
        const Spin<Dim> th_new = (-scale / kr) * m;
        e.dissipated_friction += 0.5 * kr * (spin_dot(th_old + th_new, dth) - spin_norm2(th_new) + spin_norm2(th_old));
      }
      m *= scale;
    } else if (eta_r > 0.0) {
      const double ti = k.inv_mass_i > 0.0 ? k.inv_mass_i / (1.4 * k.lever_i * k.lever_i) : 0.0;
      const double tj = k.inv_mass_j > 0.0 ? k.inv_mass_j / (1.4 * k.lever_j * k.lever_j) : 0.0;
      const double ir = 1.0 / (ti + tj);
      const double cr = 2.0 * eta_r * std::sqrt(ir * kr);
      md = -cr * wr;
      if constexpr (Track) dashpot = md;
    }
    if constexpr (Track) e.elastic_rolling += 0.5 * spin_norm2(m) / kr;
    return m + md;
  }
};

template <int Dim>
struct ConstantTorqueRolling {
  using History = NoHistory;
  static constexpr bool active = true;
  double mu_r = 0.0;
  static History zero_history() { return {}; }

  template <bool Track>
  SINKHOLE_DEM_INLINE Spin<Dim> torque(const ContactKinematics<Dim>& k, double fn, double, History&, double dt,
                   EnergyTally& e, Spin<Dim>&) const {
    const Spin<Dim> wr = rolling_part(k.w_rel, k.n);
    const double w2 = spin_norm2(wr);
    if (w2 <= 0.0 || fn <= 0.0) return zero_spin<Dim>();
    const double w = std::sqrt(w2);
    const double mag = mu_r * k.r_eff * fn;
    if constexpr (Track) e.dissipated_friction += mag * w * dt;
    return (-mag / w) * wr;
  }
};

}  // namespace sinkhole::dem
