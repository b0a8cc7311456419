#pragma once
// ContactLaw<Dim, Normal, Tangential, Rolling>: a contact law composed of three policies
// (MercuryDPM style). A new law part is one header providing the interface below; the composed
// law is a template argument of System, inlined in the contact loop (no virtual calls).
//
// Normal:     double force<Track>(kin, dt, tally, dashpot&)   normal force magnitude on i (+ = repulsive)
//             double stiffness(kin), stiffness_estimate()
// Tangential: using History; History zero_history();
//             Vec force<Track>(kin, fn, history&, dt, tally, dashpot&)   tangential force on i
//             double stiffness_estimate(), stored_energy(history)
// Rolling:    using History; static constexpr bool active; History zero_history();
//             Spin torque<Track>(kin, fn, kn, history&, dt, tally, dashpot&)  rolling torque on i
// With Track, a part books elastic energy and friction losses in the tally and reports the
// viscous part of its force in `dashpot` (see DashpotForce); without, it may ignore both.
// Torques of the tangential force use lever arms r_i, r_j from the centres (LAMMPS convention).
#include <type_traits>

#include "hertz_mindlin.hpp"
#include "kinematics.hpp"
#include "linear_normal.hpp"
#include "linear_tangential.hpp"
#include "rolling.hpp"

namespace sinkhole::dem {

/// Whether a law part reads ContactKinematics::r_eff (a part may say it does not with
/// `static constexpr bool uses_effective_radius = false;` and spare the contact loop a division).
template <class Part>
constexpr bool part_uses_effective_radius() {
  if constexpr (requires { Part::uses_effective_radius; }) return Part::uses_effective_radius;
  else return true;
}

template <int Dim, class Normal, class Tangential, class Rolling = NoRolling<Dim>>
struct ContactLaw {
  using NormalPart = Normal;
  using TangentialPart = Tangential;
  using RollingPart = Rolling;
  static constexpr int dim = Dim;
  static constexpr bool has_rolling = Rolling::active;
  static constexpr bool uses_effective_radius = part_uses_effective_radius<Normal>() ||
                                                part_uses_effective_radius<Tangential>() ||
                                                (has_rolling && part_uses_effective_radius<Rolling>());

  Normal normal{};
  Tangential tangential{};
  Rolling rolling{};

  /// Per-contact state carried with the pair (tangential displacement, rolling torque).
  struct History {
    typename Tangential::History t = Tangential::zero_history();
    [[no_unique_address]] typename Rolling::History r = Rolling::zero_history();
    /// The same contact seen from the other grain (i and j swapped): both parts are odd.
    void flip() {
      if constexpr (!std::is_same_v<typename Tangential::History, NoHistory>) t = -t;
      if constexpr (!std::is_same_v<typename Rolling::History, NoHistory>) r = -r;
    }
    /// Clears the history unless `keep` (branch-free: a multiply by 0 or 1; histories are finite).
    SINKHOLE_DEM_INLINE void keep_if(bool keep) {
      const double s = keep ? 1.0 : 0.0;
      if constexpr (!std::is_same_v<typename Tangential::History, NoHistory>) t *= s;
      if constexpr (!std::is_same_v<typename Rolling::History, NoHistory>) r *= s;
    }
  };

  /// Largest stiffness (N/m), for the time step dt = safety sqrt(m_min / k_max).
  double stiffness_estimate() const {
    const double kn = normal.stiffness_estimate();
    const double kt = tangential.stiffness_estimate();
    return kn > kt ? kn : kt;
  }

  /// Force on i (force_i; j gets -force_i) and the torques on i and j.
  template <bool Track>
  SINKHOLE_DEM_INLINE void evaluate(const ContactKinematics<Dim>& k, History& h, double dt, EnergyTally& e,
                Vec<Dim>& force_i, Spin<Dim>& torque_i, Spin<Dim>& torque_j) const {
    ContactDashpot<Dim> dash;
    evaluate<Track>(k, h, dt, e, force_i, torque_i, torque_j, dash);
  }

  /// The same, and (with Track) the viscous parts of the force on i and of the torques on i
  /// and j, whose work System books with the synchronised velocities.
  template <bool Track>
  SINKHOLE_DEM_INLINE void evaluate(const ContactKinematics<Dim>& k, History& h, double dt, EnergyTally& e,
                Vec<Dim>& force_i, Spin<Dim>& torque_i, Spin<Dim>& torque_j, ContactDashpot<Dim>& dash) const {
    DashpotForce<Dim> d;
    const double fn = normal.template force<Track>(k, dt, e, d.normal);
    const Vec<Dim> ft = tangential.template force<Track>(k, fn, h.t, dt, e, d);
    force_i = fn * k.n + ft;
    const Spin<Dim> nxf = torque_cross(k.n, ft);
    torque_i = -k.lever_i * nxf;
    torque_j = -k.lever_j * nxf;
    if constexpr (has_rolling) {
      const Spin<Dim> m = rolling.template torque<Track>(k, fn, normal.stiffness(k), h.r, dt, e, d.rolling);
      torque_i += m;
      torque_j -= m;
    }
    if constexpr (Track) {
      dash.force_i = d.normal * k.n + d.tangential;
      const Spin<Dim> nxd = torque_cross(k.n, d.tangential);
      dash.torque_i = -k.lever_i * nxd + d.rolling;
      dash.torque_j = -k.lever_j * nxd - d.rolling;
      dash.slip_force_i = d.slip;
      const Spin<Dim> nxs = torque_cross(k.n, d.slip);
      dash.slip_torque_i = -k.lever_i * nxs;
      dash.slip_torque_j = -k.lever_j * nxs;
    }
  }

  /// Energy still stored in a contact's history when it opens (then lost with the history).
  double released_energy(const History& h) const { return tangential.stored_energy(h.t); }
};

/// The thesis's law (PFC linear, Table 5.1): linear spring kn, linear shear spring ks with
/// Coulomb slider mu; viscous damping optional (LinearNormal::damping, LinearTangential::damping).
template <int Dim>
using LinearLaw = ContactLaw<Dim, LinearNormal, LinearTangential<Dim>, NoRolling<Dim>>;

/// The linear law with EPSD rolling resistance (Ai et al. 2011, type C).
template <int Dim>
using LinearRollingLaw = ContactLaw<Dim, LinearNormal, LinearTangential<Dim>, EpsdRolling<Dim>>;

/// Hertz x Mindlin (LIGGGHTS hertz/history).
template <int Dim>
using HertzMindlinLaw = ContactLaw<Dim, HertzNormal, MindlinTangential<Dim>, NoRolling<Dim>>;

/// Table 5.1 parameters: kn = ks = 1e8 N/m, mu = 0.5, no viscous damping (the thesis damps
/// with PFC local damping 0.1, an integrator option).
template <int Dim>
inline LinearLaw<Dim> table_5_1_law() {
  LinearLaw<Dim> law;
  law.normal.kn = 1.0e8;
  law.tangential.ks = 1.0e8;
  law.tangential.mu = 0.5;
  return law;
}

/// The peers' physics (shared/peers README): kn = kt = 1e8 N/m, mu = 0.5, normal and tangential
/// dashpots gamma = 2.81605e6 1/s times m_eff (restitution 0.5 for 1.5 mm grains of 2650 kg/m^3).
template <int Dim>
inline LinearLaw<Dim> peers_law(double gamma = 2.81605e6) {
  LinearLaw<Dim> law = table_5_1_law<Dim>();
  law.normal.damping = ViscousDamping::rate(gamma);
  law.tangential.damping = ViscousDamping::rate(gamma);
  return law;
}

}  // namespace sinkhole::dem
