#pragma once
// WallSet<Dim>: the walls of a system, with helpers for boxes. Walls are static.
#include <vector>

#include "wall.hpp"

namespace sinkhole::dem {

template <int Dim>
class WallSet {
public:
  using VecD = Vec<Dim>;

  /// Adds a wall; returns its index.
  std::size_t add(const Wall<Dim>& w) {
    walls_.push_back(w);
    return walls_.size() - 1;
  }

  /// The 2*Dim inward-facing planes of the box [lo, hi] (grains inside). `open_top` leaves out
  /// the upper plane of the vertical axis. Returns the index of the first plane.
  std::size_t add_box(const VecD& lo, const VecD& hi, bool open_top = false) {
    const std::size_t first = walls_.size();
    for (int k = 0; k < Dim; ++k) {
      require(hi[k] > lo[k], "WallSet::add_box: hi must exceed lo in every direction");
      add(Wall<Dim>::plane(lo, VecD::Unit(k)));
      if (!(open_top && k == vertical_axis<Dim>)) add(Wall<Dim>::plane(hi, -VecD::Unit(k)));
    }
    return first;
  }

  std::size_t size() const { return walls_.size(); }
  bool empty() const { return walls_.empty(); }
  const Wall<Dim>& operator[](std::size_t i) const { return walls_[i]; }
  Wall<Dim>& operator[](std::size_t i) { return walls_[i]; }
  auto begin() const { return walls_.begin(); }
  auto end() const { return walls_.end(); }

private:
  std::vector<Wall<Dim>> walls_;
};

}  // namespace sinkhole::dem
