#pragma once
// Boundary conditions of the Darcy grid (Sec. 5.2.2, Sec. 7.3.2):
//  - every boundary face is impermeable unless it belongs to a patch;
//  - a head patch prescribes phi on its faces: phi_f = base_f + level, where `level` can follow
//    time (the water level above the sand) through an optional function of t;
//  - the defect patch is a head patch whose base is the elevation of each face centre: in the
//    pipe the pressure is zero, so phi = elevation head (Sec. 7.3.2); `level` is then a pressure
//    head inside the pipe (0 for a free-draining pipe);
//  - a flux patch prescribes the inflow per unit face area (m/s, positive INTO the domain; the
//    thesis's q-bar of Sec. 5.2.2 is the outward flux, i.e. -inflow);
//  - fixed cells: any cell can be given a prescribed head (an internal drained region, e.g. the
//    "fully drained circle" of Eq. 2.1's equivalent-circle model).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "grid.hpp"

namespace sinkhole::darcy {

enum class BoundaryKind { impermeable, head, flux };

struct Patch {
  std::string name;
  BoundaryKind kind = BoundaryKind::head;
  Side side;
  bool defect = false;                       // a defect patch (phi = elevation + level)
  std::vector<std::size_t> cells;            // boundary cells whose face on `side` is in the patch
  std::vector<double> base;                  // per face: head offset (defect: elevation)
  double level = 0.0;                        // uniform part: head (m) or inflow (m/s)
  std::function<double(double)> level_of_time;  // optional level(t) for transient solves
  /// The prescribed value on face f (head in m, or inflow in m/s).
  double value(std::size_t f) const { return base[f] + level; }
};

using PatchId = int;

template <class Coord>
class BoundaryConditions {
public:
  static constexpr int dim = Coord::dim;
  static constexpr int space_dim = Coord::space_dim;

  explicit BoundaryConditions(const Grid<Coord>& grid) : grid_(&grid) {
    for (int s = 0; s < 2 * dim; ++s) {
      const Side side{s / 2, (s % 2) == 1};
      face_patch_[s].assign(grid.size() / static_cast<std::size_t>(grid.cells(side.axis)), -1);
    }
    fixed_.assign(grid.size(), 0);
    fixed_value_.assign(grid.size(), 0.0);
  }

  /// Index of the face of boundary cell c on its side's face list.
  std::size_t face_slot(std::size_t c, Side s) const {
    const std::size_t st = grid_->stride(s.axis);
    const std::size_t n = static_cast<std::size_t>(grid_->cells(s.axis));
    return c % st + (c / (st * n)) * st;
  }

  /// Adds a patch on side s covering the boundary faces whose centre (Cartesian point) satisfies
  /// `select`. Throws if the selection is empty or a face already belongs to another patch.
  template <class Select>
  PatchId add_patch(std::string name, BoundaryKind kind, Side s, Select&& select, double level = 0.0,
                    bool defect = false, double datum = 0.0) {
    require(s.axis >= 0 && s.axis < dim, "add_patch: side axis out of range");
    Patch p;
    p.name = std::move(name);
    p.kind = kind;
    p.side = s;
    p.defect = defect;
    p.level = level;
    const PatchId id = static_cast<PatchId>(patches_.size());
    for (std::size_t c : grid_->boundary_cells(s)) {
      const auto xf = grid_->coord().to_cartesian(grid_->face_centre(c, s));
      if (!select(xf)) continue;
      int& owner = face_patch_[s.id()][face_slot(c, s)];
      require(owner < 0, "add_patch '" + p.name + "': a face already belongs to patch '" +
                             (owner >= 0 ? patches_[static_cast<std::size_t>(owner)].name : std::string()) + "'");
      owner = id;
      p.cells.push_back(c);
      p.base.push_back(defect ? xf[space_dim - 1] - datum : 0.0);
    }
    require(!p.cells.empty(), "add_patch '" + p.name + "': no boundary face selected");
    patches_.push_back(std::move(p));
    return id;
  }

  /// Prescribed head `head` (m) on the faces of side s (all faces, or those selected).
  PatchId add_head(std::string name, Side s, double head) {
    return add_patch(std::move(name), BoundaryKind::head, s, [](const auto&) { return true; }, head);
  }
  template <class Select>
  PatchId add_head(std::string name, Side s, double head, Select&& select) {
    return add_patch(std::move(name), BoundaryKind::head, s, std::forward<Select>(select), head);
  }
  /// Prescribed inflow (m/s into the domain) on side s.
  template <class Select>
  PatchId add_flux(std::string name, Side s, double inflow, Select&& select) {
    return add_patch(std::move(name), BoundaryKind::flux, s, std::forward<Select>(select), inflow);
  }
  /// The defect: faces of side s where the pressure is zero, so phi = elevation - datum + pressure_head
  /// (Sec. 7.3.2). `datum` is the elevation (last Cartesian coordinate) of phi's datum plane.
  template <class Select>
  PatchId add_defect(std::string name, Side s, Select&& select, double datum = 0.0, double pressure_head = 0.0) {
    return add_patch(std::move(name), BoundaryKind::head, s, std::forward<Select>(select), pressure_head, true,
                     datum);
  }

  Patch& patch(PatchId id) { return patches_.at(static_cast<std::size_t>(id)); }
  const Patch& patch(PatchId id) const { return patches_.at(static_cast<std::size_t>(id)); }
  const std::vector<Patch>& patches() const { return patches_; }
  PatchId find(const std::string& name) const {
    for (std::size_t i = 0; i < patches_.size(); ++i)
      if (patches_[i].name == name) return static_cast<PatchId>(i);
    throw Error("darcy: no boundary patch named '" + name + "'");
  }
  /// Sets the uniform level (head m, or inflow m/s) of a patch, e.g. the water level each interval.
  void set_level(PatchId id, double level) {
    require(std::isfinite(level), "set_level: the level of patch '" + patch(id).name + "' is not finite");
    patch(id).level = level;
  }
  /// Makes the level follow f(t) in transient solves (update_time(t) evaluates it).
  void set_level_function(PatchId id, std::function<double(double)> f) { patch(id).level_of_time = std::move(f); }
  /// Evaluates every time-dependent level at time t.
  void update_time(double t) {
    for (auto& p : patches_)
      if (p.level_of_time) set_level(static_cast<PatchId>(&p - patches_.data()), p.level_of_time(t));
  }

  /// Patch id of the face of cell c on side s, or -1 (impermeable / interior).
  int patch_of(std::size_t c, Side s) const { return face_patch_[s.id()][face_slot(c, s)]; }
  /// Value prescribed on that face (head or inflow).
  double face_value(std::size_t c, Side s) const {
    const int id = patch_of(c, s);
    const Patch& p = patches_[static_cast<std::size_t>(id)];
    // faces are stored in boundary-cell order; find the position by binary search
    const auto it = std::lower_bound(p.cells.begin(), p.cells.end(), c);
    return p.value(static_cast<std::size_t>(it - p.cells.begin()));
  }

  /// Prescribes head `value` in cell c (an internal drained region or a fixed-head cell).
  void fix_cell(std::size_t c, double value) {
    require(c < fixed_.size(), "fix_cell: cell index out of range");
    require(std::isfinite(value), "fix_cell: head is not finite");
    fixed_[c] = 1;
    fixed_value_[c] = value;
  }
  /// Fixes every cell whose Cartesian centre satisfies `inside` to head value(x). Returns the count.
  template <class Inside, class Value>
  std::size_t fix_cells_where(Inside&& inside, Value&& value) {
    std::size_t count = 0;
    for (std::size_t c = 0; c < grid_->size(); ++c) {
      const auto x = grid_->cell_centre_cartesian(c);
      if (inside(x)) {
        fix_cell(c, value(x));
        ++count;
      }
    }
    return count;
  }
  void release_cell(std::size_t c) { fixed_[c] = 0; }
  void clear_fixed_cells() { std::fill(fixed_.begin(), fixed_.end(), std::uint8_t{0}); }
  bool is_fixed(std::size_t c) const { return fixed_[c] != 0; }
  double fixed_value(std::size_t c) const { return fixed_value_[c]; }
  const std::vector<std::uint8_t>& fixed_mask() const { return fixed_; }
  bool any_fixed() const {
    for (auto f : fixed_)
      if (f) return true;
    return false;
  }
  bool any_head() const {
    for (const auto& p : patches_)
      if (p.kind == BoundaryKind::head) return true;
    return any_fixed();
  }
  const Grid<Coord>& grid() const { return *grid_; }
  /// Re-points at a grid of the same shape (used when the owner is copied or moved).
  void rebind(const Grid<Coord>& g) { grid_ = &g; }

private:
  const Grid<Coord>* grid_;
  std::array<std::vector<int>, 2 * dim> face_patch_;
  std::vector<Patch> patches_;
  std::vector<std::uint8_t> fixed_;
  std::vector<double> fixed_value_;
};

}  // namespace sinkhole::darcy
