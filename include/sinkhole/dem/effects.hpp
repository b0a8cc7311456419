#pragma once
// Effects: caller-supplied forces and hooks folded into System::step(effects...) at compile
// time. An effect is any object with some of these members (detected with requires; a missing
// one costs nothing):
//   void pre_force(System& s)                      after the drift (and any neighbour rebuild),
//                                                  before the contact forces: compute fields here
//   void add_force(const Particles<Dim>& p, std::size_t i, Vec<Dim>& f, Spin<Dim>& t) const
//                                                  per-grain force/torque, called from the
//                                                  (OpenMP) integration loop: must be thread-safe
//   bool needs_pre_force() const                   whether pre_force has work this step (without
//                                                  it: always); a step whose effects need none
//                                                  runs its drift and forces in one parallel region
//   void post_step(System& s)                      after the step (and erosion)
// Gravity, a per-grain force array and a lambda wrapper are provided.
#include <concepts>
#include <utility>
#include <vector>

#include "../core/constants.hpp"
#include "domain.hpp"
#include "particles.hpp"

namespace sinkhole::dem {

template <class E, class S>
concept HasPreForce = requires(E& e, S& s) { e.pre_force(s); };
template <class E>
concept HasPreForceQuery = requires(const E& e) { { e.needs_pre_force() } -> std::convertible_to<bool>; };
template <class E, class S>
concept HasPostStep = requires(E& e, S& s) { e.post_step(s); };
template <class E, int Dim>
concept HasAddForce = requires(const E& e, const Particles<Dim>& p, std::size_t i, Vec<Dim>& f, Spin<Dim>& t) {
  e.add_force(p, i, f, t);
};

/// Uniform gravity; default 9.81 m/s^2 along -vertical (y in 2D, z in 3D).
template <int Dim>
struct Gravity {
  Vec<Dim> g = -constants::gravity * Vec<Dim>::Unit(vertical_axis<Dim>);
  Gravity() = default;
  explicit Gravity(const Vec<Dim>& acceleration) : g(acceleration) {}
  void add_force(const Particles<Dim>& p, std::size_t i, Vec<Dim>& f, Spin<Dim>&) const {
    if (p.inv_mass[i] > 0.0) f += p.mass[i] * g;
  }
  /// Potential energy -sum m g.x (J), zero at the origin.
  double potential_energy(const Particles<Dim>& p) const {
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.inv_mass[i] > 0.0) e -= p.mass[i] * g.dot(p.position[i]);
    return e;
  }
};

/// A force per grain, by storage index, that the caller (e.g. the fluid coupling) fills in
/// its own pre_force hook; sized to the particle count automatically (zero for new grains).
template <int Dim>
struct GrainForces {
  std::vector<Vec<Dim>> force;
  template <class S>
  void pre_force(S& s) { force.resize(s.particles().size(), Vec<Dim>::Zero()); }
  void add_force(const Particles<Dim>&, std::size_t i, Vec<Dim>& f, Spin<Dim>&) const {
    if (i < force.size()) f += force[i];
  }
};

/// Wraps a callable `Vec<Dim> fn(const Particles<Dim>&, std::size_t i)` as an effect.
template <int Dim, class F>
struct ForceFunction {
  F fn;
  void add_force(const Particles<Dim>& p, std::size_t i, Vec<Dim>& f, Spin<Dim>&) const { f += fn(p, i); }
};
template <int Dim, class F>
ForceFunction<Dim, F> force_function(F fn) { return {std::move(fn)}; }

}  // namespace sinkhole::dem
