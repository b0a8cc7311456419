#pragma once
// Hertz normal x Mindlin (no-slip, incremental) tangential: the second normal x tangential pair,
// as in LIGGGHTS's hertz/history. With a = sqrt(R* delta):
//   F_n = (4/3) E* a delta,  S_n = 2 E* a,  S_t = 8 G* a,
//   restitution damping c = 2 sqrt(5/6) zeta sqrt(S m*) (LIGGGHTS), zeta = -ln e / sqrt(pi^2 + ln^2 e),
//   elastic energy (8/15) E* a delta^2.
// E* and G* are the effective moduli of the pair: for two grains of one material
// E* = E / (2 (1 - nu^2)), G* = E / (4 (2 - nu)(1 + nu)); see hertz_mindlin_material().
#include <cmath>

#include "kinematics.hpp"
#include "tangential_slider.hpp"
#include "viscous_damping.hpp"

namespace sinkhole::dem {

struct HertzNormal {
  double effective_modulus = 0.0;        // E* (Pa)
  ViscousDamping damping{};              // restitution -> LIGGGHTS form; rate -> gamma m*
  /// Stiffness used only for the time-step estimate (N/m): S_n at a typical overlap. Set it,
  /// e.g. with stiffness_at(R*, delta).
  double reference_stiffness = 0.0;

  double stiffness_at(double r_eff, double overlap) const {
    return 2.0 * effective_modulus * std::sqrt(r_eff * overlap);
  }
  double stiffness_estimate() const { return reference_stiffness; }
  template <int Dim>
  double stiffness(const ContactKinematics<Dim>& k) const { return stiffness_at(k.r_eff, k.overlap); }

  template <bool Track, int Dim>
  SINKHOLE_DEM_INLINE double force(const ContactKinematics<Dim>& k, double, EnergyTally& e,
                                   double& dashpot) const {
    const double a = std::sqrt(k.r_eff * k.overlap);
    double fn = 4.0 / 3.0 * effective_modulus * a * k.overlap;
    if constexpr (Track) e.elastic_normal += 8.0 / 15.0 * effective_modulus * a * k.overlap * k.overlap;
    if (damping.active()) {
      double c = 0.0;
      if (damping.mode() == ViscousDamping::Mode::rate) c = damping.value() * k.m_eff;
      else c = 2.0 * std::sqrt(5.0 / 6.0) * damping.zeta() * std::sqrt(2.0 * effective_modulus * a * k.m_eff);
      const double fd = -c * k.vn;
      fn += fd;
      if constexpr (Track) dashpot = fd;
    }
    return fn;
  }
};

template <int Dim>
struct MindlinTangential {
  using History = Vec<Dim>;
  double effective_shear_modulus = 0.0;  // G* (Pa)
  double mu = 0.5;
  ViscousDamping damping{};

  static History zero_history() { return History::Zero(); }
  double stiffness_estimate() const { return 0.0; }  // the normal part sets the time step
  /// The Mindlin stiffness vanishes with the overlap: nothing is left when the contact opens.
  double stored_energy(const History&) const { return 0.0; }

  template <bool Track>
  SINKHOLE_DEM_INLINE Vec<Dim> force(const ContactKinematics<Dim>& k, double fn, History& xi, double dt,
                 EnergyTally& e, DashpotForce<Dim>& dashpot) const {
    const double st = 8.0 * effective_shear_modulus * std::sqrt(k.r_eff * k.overlap);
    double c = 0.0;
    if (damping.active()) {
      if (damping.mode() == ViscousDamping::Mode::rate) c = damping.value() * k.m_eff;
      else c = 2.0 * std::sqrt(5.0 / 6.0) * damping.zeta() * std::sqrt(st * k.m_eff);
    }
    if (st <= 0.0) { xi.setZero(); return Vec<Dim>::Zero(); }
    return detail::spring_slider<Track>(k, fn, xi, dt, st, c, mu, e, dashpot);
  }
};

/// Effective moduli of two grains of one material (Young's modulus E, Poisson ratio nu).
struct HertzMindlinMaterial {
  double effective_modulus;
  double effective_shear_modulus;
};
inline HertzMindlinMaterial hertz_mindlin_material(double young_modulus, double poisson_ratio) {
  return {young_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio)),
          young_modulus / (4.0 * (2.0 - poisson_ratio) * (1.0 + poisson_ratio))};
}

}  // namespace sinkhole::dem
