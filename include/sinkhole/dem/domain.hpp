#pragma once
// Domain<Dim>: the simulation box and which directions are periodic. Only the periodic
// directions use the box bounds (grains are wrapped into [lo, hi) at neighbour rebuilds and
// pairs use the minimum image); in the other directions the cell grid follows the grains.
// A 3D domain can instead be a wedge about a vertical axis with rotationally periodic sides
// (neighbor/wedge.hpp), the DEM half of the axisymmetric variant.
// Convention: the last axis is vertical (y in 2D, z in 3D); gravity points along -e_{Dim-1}.
#include <array>
#include <string>

#include "../core/error.hpp"
#include "../core/vec.hpp"
#include "neighbor/wedge.hpp"

namespace sinkhole::dem {

/// Index of the vertical axis (y in 2D, z in 3D).
template <int Dim>
inline constexpr int vertical_axis = Dim - 1;

template <int Dim>
struct Domain {
  Vec<Dim> lo = Vec<Dim>::Zero();
  Vec<Dim> hi = Vec<Dim>::Zero();
  std::array<bool, Dim> periodic{};
  Wedge wedge{};  // 3D only: rotationally periodic sides about a vertical axis

  /// A wedge of `angle` (rad) about the vertical axis through (x, y) = axis.
  static Domain wedge_about(double angle, double axis_x, double axis_y) {
    Domain d{};
    d.wedge = Wedge{angle, axis_x, axis_y};
    d.validate();
    return d;
  }

  /// A domain with no periodic direction (walls bound the grains).
  static Domain open() { return {}; }
  /// A box [lo, hi) with the given periodic directions.
  static Domain box(const Vec<Dim>& lo, const Vec<Dim>& hi, std::array<bool, Dim> periodic) {
    Domain d{lo, hi, periodic};
    d.validate();
    return d;
  }

  bool any_periodic() const {
    for (bool p : periodic)
      if (p) return true;
    return false;
  }
  double length(int k) const { return hi[k] - lo[k]; }

  void validate() const {
    for (int k = 0; k < Dim; ++k)
      if (periodic[k])
        require(hi[k] > lo[k], "Domain: periodic direction " + std::to_string(k) +
                                   " needs hi > lo, got lo = " + std::to_string(lo[k]) +
                                   ", hi = " + std::to_string(hi[k]));
    if (wedge.active()) {
      require(Dim == 3, "Domain: a rotationally periodic wedge needs 3D");
      wedge.validate();
      for (int k = 0; k + 1 < Dim; ++k)
        require(!periodic[k], "Domain: a wedge cannot also be periodic in a horizontal direction");
    }
  }
};

}  // namespace sinkhole::dem
