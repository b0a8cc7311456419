#pragma once
// Particles<Dim>: structure-of-arrays storage of the grains (one contiguous array per
// property). 2D disks carry the mass and moment of inertia of a sphere of the same diameter
// (DESIGN section 3): m = rho (4/3) pi r^3 and I = (2/5) m r^2 in both dimensions.
//
// Grain ids are stable (never reused) while the storage order changes: removal swaps with the
// last grain, and the neighbour list re-sorts grains into cell order at every rebuild. Both are
// deterministic. Use `index_of(id)` to find a grain after a reorder.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/vec.hpp"
#include "spin.hpp"

namespace sinkhole::dem {

/// Where a grain came from: the initial packing, or supplied later (the supply layer).
enum class GrainTag : std::uint8_t { original = 0, supplied = 1 };

using GrainId = std::uint32_t;

/// Volume of the sphere of radius r (also the volume a 2D disk stands for).
inline double sphere_volume(double radius) {
  return 4.0 / 3.0 * constants::pi * radius * radius * radius;
}

template <int Dim>
class Particles {
  static_assert(valid_dimension<Dim>, "Particles<Dim>: Dim must be 2 (disks) or 3 (spheres)");

public:
  using VecD = Vec<Dim>;
  using SpinD = Spin<Dim>;
  static constexpr int dim = Dim;

  // --- the arrays (read and write values freely; change the size only through add/remove) ---
  std::vector<VecD> position;
  std::vector<VecD> velocity;
  std::vector<SpinD> spin;       // angular velocity (rad/s)
  std::vector<VecD> force;       // total force of the last force evaluation (N)
  std::vector<SpinD> torque;     // total torque of the last force evaluation (N m)
  std::vector<double> radius;    // m
  std::vector<double> mass;      // kg
  std::vector<double> inv_mass;  // 1/kg (0 for a fixed grain)
  std::vector<double> inertia;   // kg m^2
  std::vector<double> inv_inertia;
  std::vector<GrainId> id;
  std::vector<GrainTag> tag;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }

  /// Adds a grain of the given radius (m) and solid density (kg/m^3); returns its id.
  GrainId add(const VecD& x, double grain_radius, double density, const VecD& v = VecD::Zero(),
              GrainTag grain_tag = GrainTag::original) {
    require(std::isfinite(grain_radius) && grain_radius > 0.0,
            "Particles::add: radius must be positive and finite, got " + std::to_string(grain_radius));
    require(std::isfinite(density) && density > 0.0,
            "Particles::add: density must be positive and finite, got " + std::to_string(density));
    require(x.allFinite() && v.allFinite(), "Particles::add: position and velocity must be finite");
    const double m = density * sphere_volume(grain_radius);
    const double inert = 0.4 * m * grain_radius * grain_radius;
    const GrainId new_id = next_id_++;
    position.push_back(x);
    velocity.push_back(v);
    spin.push_back(zero_spin<Dim>());
    force.push_back(VecD::Zero());
    torque.push_back(zero_spin<Dim>());
    radius.push_back(grain_radius);
    mass.push_back(m);
    inv_mass.push_back(1.0 / m);
    inertia.push_back(inert);
    inv_inertia.push_back(1.0 / inert);
    id.push_back(new_id);
    tag.push_back(grain_tag);
    return new_id;
  }

  /// Removes the grain at storage index i by moving the last grain into its place.
  void remove_at(std::size_t i) {
    require(i < size(), "Particles::remove_at: index " + std::to_string(i) + " out of range (size " +
                            std::to_string(size()) + ")");
    const std::size_t last = size() - 1;
    if (i != last) {
      position[i] = position[last];
      velocity[i] = velocity[last];
      spin[i] = spin[last];
      force[i] = force[last];
      torque[i] = torque[last];
      radius[i] = radius[last];
      mass[i] = mass[last];
      inv_mass[i] = inv_mass[last];
      inertia[i] = inertia[last];
      inv_inertia[i] = inv_inertia[last];
      id[i] = id[last];
      tag[i] = tag[last];
    }
    position.pop_back();
    velocity.pop_back();
    spin.pop_back();
    force.pop_back();
    torque.pop_back();
    radius.pop_back();
    mass.pop_back();
    inv_mass.pop_back();
    inertia.pop_back();
    inv_inertia.pop_back();
    id.pop_back();
    tag.pop_back();
  }

  /// Storage index of a grain id, or size() if absent (linear search; for tests and tools).
  std::size_t index_of(GrainId grain_id) const {
    for (std::size_t i = 0; i < size(); ++i)
      if (id[i] == grain_id) return i;
    return size();
  }

  /// Makes a grain immovable (infinite mass and inertia), e.g. a fixed boundary grain.
  void fix(std::size_t i) {
    inv_mass[i] = 0.0;
    inv_inertia[i] = 0.0;
    velocity[i].setZero();
    spin[i] = zero_spin<Dim>();
  }

  /// Reorders every array by `order` (new index k takes old index order[k]).
  void permute(const std::vector<std::uint32_t>& order) {
    apply(position, order);
    apply(velocity, order);
    apply(spin, order);
    apply(force, order);
    apply(torque, order);
    apply(radius, order);
    apply(mass, order);
    apply(inv_mass, order);
    apply(inertia, order);
    apply(inv_inertia, order);
    apply(id, order);
    apply(tag, order);
  }

  /// One past the largest id handed out so far.
  GrainId id_bound() const { return next_id_; }

  /// Bytes of grain storage per grain (for the benchmark counter).
  static constexpr std::size_t bytes_per_grain() {
    return 3 * sizeof(VecD) + 2 * sizeof(SpinD) + 5 * sizeof(double) + sizeof(GrainId) + sizeof(GrainTag);
  }

  void reserve(std::size_t n) {
    position.reserve(n); velocity.reserve(n); spin.reserve(n); force.reserve(n); torque.reserve(n);
    radius.reserve(n); mass.reserve(n); inv_mass.reserve(n); inertia.reserve(n);
    inv_inertia.reserve(n); id.reserve(n); tag.reserve(n);
  }

private:
  GrainId next_id_ = 0;

  template <class T>
  static void apply(std::vector<T>& a, const std::vector<std::uint32_t>& order) {
    std::vector<T> out(a.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
    a.swap(out);
  }
};

}  // namespace sinkhole::dem
