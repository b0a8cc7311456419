#pragma once
// NeighborList<Dim, History>: cell list with a Verlet skin (O(N) build), half pair list in
// compressed-row form with the contact history stored next to each pair, and a per-grain list
// of candidate wall contacts. At every build:
//  1. periodic directions are wrapped into the domain;
//  2. grains are binned into cubic cells of side >= 2 r_max + skin and re-sorted in cell order
//     (vertical axis slowest), so that neighbours sit close in memory;
//  3. each grain i lists the grains j > i of its own and the neighbouring cells closer than
//     r_i + r_j + skin (minimum image across periodic sides) -- each pair once (Newton's 3rd law);
//  4. the history of a pair that was listed before is carried over by matching grain ids.
// In a wedge domain (wedge.hpp) step 1 also turns grains that left the sector back into it, and
// a second list holds the pairs across the rotationally periodic sides: grain cross_i[k] with
// the image of grain cross_j[k] rotated by minus the wedge angle (found by looking up the image
// of every grain near the side phi = angle in the cell grid); its history is in cross_i's frame.
// Histories carried over are turned with their grain's frame when it wraps.
// Rebuild when the largest displacement since the last build exceeds skin/2 (System does it).
//
// Deterministic threading: the cell layers along the vertical axis form slabs; a row of slab s
// only touches grains of slabs s and s+1 (and, across a periodic vertical side, slab 0 touches
// the last slab). Slabs of one colour (2 colours, or 3 with a periodic vertical side) never
// share a grain, so they run concurrently without locks; a slab starts once the slabs of lower
// colours that share its grains are done (System::wait_for_lower_colours), so every grain receives
// its contributions in colour order, whatever the number of threads.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "../../core/error.hpp"
#include "../domain.hpp"
#include "../particles.hpp"
#include "../walls/wall_set.hpp"
#include "wedge.hpp"

namespace sinkhole::dem {

template <int Dim, class History>
class NeighborList {
public:
  using VecD = Vec<Dim>;
  static constexpr std::uint32_t absent = std::numeric_limits<std::uint32_t>::max();

  // Half pair list: row i holds neighbour[offset[i] .. offset[i+1]) (all > i) and their histories.
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> neighbor;
  std::vector<History> history;
  // Candidate wall contacts of grain i: wall_index[wall_offset[i] .. wall_offset[i+1]).
  std::vector<std::uint32_t> wall_offset;
  std::vector<std::uint32_t> wall_index;
  std::vector<History> wall_history;
  // Wedge pairs: grain cross_i[k] (real) with the image of cross_j[k] rotated by -angle (serial).
  std::vector<std::uint32_t> cross_i, cross_j;
  std::vector<History> cross_history;
  Wedge wedge{};
  // Slabs for the coloured parallel loop: grains [slab_start[s], slab_start[s+1]).
  std::vector<std::uint32_t> slab_start;
  int colours = 2;
  // Positions at the last build (for the skin criterion).
  std::vector<VecD> reference_position;
  // Minimum image: period[k] and 1/period[k] (0 in non-periodic directions).
  VecD period = VecD::Zero();
  VecD inv_period = VecD::Zero();
  bool periodic = false;

  double skin() const { return skin_; }
  std::size_t pair_count() const { return neighbor.size(); }
  std::size_t build_count() const { return builds_; }
  std::size_t cell_count() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }
  double cell_size(int k) const { return cell_size_[k]; }

  /// Bytes of neighbour and contact storage (pairs, histories, walls, cells, slabs, reference).
  std::size_t bytes() const {
    return offset.capacity() * 4 + neighbor.capacity() * 4 + history.capacity() * sizeof(History) +
           wall_offset.capacity() * 4 + wall_index.capacity() * 4 +
           wall_history.capacity() * sizeof(History) + slab_start.capacity() * 4 +
           reference_position.capacity() * sizeof(VecD) + cell_start_.capacity() * 4 +
           (cross_i.capacity() + cross_j.capacity()) * 4 + cross_history.capacity() * sizeof(History);
  }

  /// Minimum-image separation x_i - x_j.
  VecD separation(const VecD& xi, const VecD& xj) const {
    VecD d = xi - xj;
    if (periodic)
      for (int k = 0; k < Dim; ++k) d[k] -= period[k] * std::nearbyint(d[k] * inv_period[k]);
    return d;
  }

  /// Builds the lists; re-sorts `p` in cell order. Carries histories over by grain id.
  void build(Particles<Dim>& p, const Domain<Dim>& domain, const WallSet<Dim>& walls, double skin_length) {
    require(std::isfinite(skin_length) && skin_length > 0.0,
            "NeighborList: the skin must be positive, got " + std::to_string(skin_length));
    skin_ = skin_length;
    ++builds_;
    const std::size_t n = p.size();
    require(n < absent, "NeighborList: too many grains");
    domain.validate();

    // Remember the old lists by grain id.
    old_ids_.swap(built_ids_);
    old_offset_.swap(offset);
    old_neighbor_.swap(neighbor);
    old_history_.swap(history);
    old_wall_offset_.swap(wall_offset);
    old_wall_index_.swap(wall_index);
    old_wall_history_.swap(wall_history);
    old_cross_i_.swap(cross_i);
    old_cross_j_.swap(cross_j);
    old_cross_history_.swap(cross_history);
    cross_i.clear();
    cross_j.clear();
    cross_history.clear();
    const bool had_old = old_offset_.size() == old_ids_.size() + 1 && !old_ids_.empty();

    // 1. periodic wrap
    periodic = domain.any_periodic();
    for (int k = 0; k < Dim; ++k) {
      period[k] = domain.periodic[k] ? domain.length(k) : 0.0;
      inv_period[k] = domain.periodic[k] ? 1.0 / domain.length(k) : 0.0;
    }
    if (periodic)
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < Dim; ++k)
          if (domain.periodic[k]) {
            double& x = p.position[i][k];
            x -= period[k] * std::floor((x - domain.lo[k]) * inv_period[k]);
            if (x >= domain.hi[k]) x = domain.lo[k];  // rounding at the upper side
          }
    wedge = domain.wedge;
    if (wedge.active()) wedge.cache();
    if constexpr (Dim == 3) wrap_into_wedge(p);

    // 2. grid
    double r_max = 0.0;
    VecD lo = VecD::Constant(std::numeric_limits<double>::max());
    VecD hi = VecD::Constant(std::numeric_limits<double>::lowest());
    for (std::size_t i = 0; i < n; ++i) {
      r_max = std::max(r_max, p.radius[i]);
      lo = lo.cwiseMin(p.position[i]);
      hi = hi.cwiseMax(p.position[i]);
    }
    if (n == 0) { lo.setZero(); hi.setZero(); }
    const double cutoff = 2.0 * r_max + skin_;
    double cs = cutoff;
    for (;;) {
      std::size_t total = 1;
      for (int k = 0; k < Dim; ++k) {
        if (domain.periodic[k]) {
          // Two cutoffs make the minimum image unique (a grain sees one image of another);
          // with 1 or 2 cells per period the neighbour cells are visited once each.
          const int c = static_cast<int>(std::floor(domain.length(k) / cutoff));
          require(c >= 2, "NeighborList: periodic direction " + std::to_string(k) + " is " +
                              std::to_string(domain.length(k)) +
                              " m long; it must be at least 2 cutoffs (2 x (2 r_max + skin) = " +
                              std::to_string(2 * cutoff) + " m)");
          nc_[k] = c;
          cell_size_[k] = domain.length(k) / c;
          grid_lo_[k] = domain.lo[k];
        } else {
          nc_[k] = static_cast<int>(std::floor((hi[k] - lo[k]) / cs)) + 1;
          cell_size_[k] = cs;
          grid_lo_[k] = lo[k];
        }
        total *= static_cast<std::size_t>(nc_[k]);
      }
      if (total <= 8 * n + 64) break;
      cs *= 1.26;  // a sparse, spread-out system: coarser cells
    }
    std::size_t ncell = 1;
    for (int k = 0; k < Dim; ++k) ncell *= static_cast<std::size_t>(nc_[k]);

    // 3. counting sort in cell order (stable: deterministic)
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) cell_of_[i] = cell_index(p.position[i]);
    cell_start_.assign(ncell + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
    for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
    order_.resize(n);
    {
      fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
      for (std::size_t i = 0; i < n; ++i) order_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }
    p.permute(order_);
    {
      std::vector<std::uint32_t> sorted_cell(n);
      for (std::size_t k = 0; k < n; ++k) sorted_cell[k] = cell_of_[order_[k]];
      cell_of_.swap(sorted_cell);
    }

    // id -> old index
    if (had_old) {
      old_index_of_id_.assign(p.id_bound(), absent);
      for (std::size_t i = 0; i < old_ids_.size(); ++i) old_index_of_id_[old_ids_[i]] = static_cast<std::uint32_t>(i);
      if (wedge.active()) index_old_cross();
    }

    // 4. pairs
    offset.assign(n + 1, 0);
    neighbor.clear();
    history.clear();
    neighbor.reserve(old_neighbor_.size() + n);
    history.reserve(old_neighbor_.size() + n);
    for (std::size_t i = 0; i < n; ++i) {
      const VecD xi = p.position[i];
      const double ri = p.radius[i] + skin_;
      std::array<int, Dim> ci = coords(cell_of_[i]);
      const std::size_t own = cell_of_[i];
      for_each_neighbor_cell(ci, [&](std::size_t c) {
        if (c < own) return;
        std::uint32_t j = c == own ? static_cast<std::uint32_t>(i + 1) : cell_start_[c];
        const std::uint32_t end = cell_start_[c + 1];
        for (; j < end; ++j) {
          const VecD d = separation(xi, p.position[j]);
          const double rc = ri + p.radius[j];
          if (d.squaredNorm() < rc * rc) {
            neighbor.push_back(j);
            history.push_back(!had_old ? History{}
                              : wedge.active() ? carried_history(p.id[i], p.id[j], 0)
                                               : old_pair_history(p.id[i], p.id[j]));
          }
        }
      });
      offset[i + 1] = static_cast<std::uint32_t>(neighbor.size());
    }

    // 5. walls
    wall_offset.assign(n + 1, 0);
    wall_index.clear();
    wall_history.clear();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t w = 0; w < walls.size(); ++w) {
        VecD nrm = VecD::Zero();
        const double s = walls[w].gap(p.position[i], nrm);
        if (s < p.radius[i] + skin_) {
          wall_index.push_back(static_cast<std::uint32_t>(w));
          History h = had_old ? old_wall_history(p.id[i], static_cast<std::uint32_t>(w)) : History{};
          if (wedge.active()) rotate_history(h, wedge, wrap_of(p.id[i]));
          wall_history.push_back(h);
        }
      }
      wall_offset[i + 1] = static_cast<std::uint32_t>(wall_index.size());
    }

    // 5b. pairs across the wedge's sides
    if constexpr (Dim == 3) {
      if (wedge.active()) build_cross_pairs(p, r_max, had_old);
    }

    // 6. slabs along the vertical (slowest) axis
    constexpr int vz = Dim - 1;
    const int layers = nc_[vz];
    std::size_t per_layer = 1;
    for (int k = 0; k < vz; ++k) per_layer *= static_cast<std::size_t>(nc_[k]);
    int slabs = layers;
    colours = 2;
    if (domain.periodic[vz]) {
      colours = 3;
      slabs = 3 * (layers / 3);
      if (slabs == 0) {  // fewer than 3 layers round a periodic vertical side: one serial slab
        slabs = 1;
        colours = 1;
      }
    }
    slab_start.assign(static_cast<std::size_t>(slabs) + 1, 0);
    for (int s = 0; s < slabs; ++s) slab_start[s] = cell_start_[static_cast<std::size_t>(s) * per_layer];
    slab_start[slabs] = static_cast<std::uint32_t>(n);  // the last slab takes any extra layers

    reference_position = p.position;
    built_ids_ = p.id;
  }

  /// Largest squared displacement since the last build.
  double max_displacement2(const Particles<Dim>& p) const {
    double m = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) m = std::max(m, (p.position[i] - reference_position[i]).squaredNorm());
    return m;
  }

  /// The listed pairs as grain-id pairs (smaller id first), sorted; for tests.
  std::vector<std::pair<GrainId, GrainId>> id_pairs(const Particles<Dim>& p) const {
    std::vector<std::pair<GrainId, GrainId>> out;
    for (std::size_t i = 0; i + 1 < offset.size(); ++i)
      for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) {
        GrainId a = p.id[i], b = p.id[neighbor[k]];
        out.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(out.begin(), out.end());
    return out;
  }

  /// A contact history saved by grain ids (a checkpoint's): grain a with grain b (a wedge pair:
  /// with b's image), the history in a's frame; or grain a with wall `b`.
  struct SavedContact {
    GrainId a;
    std::uint32_t b;
    History h;
  };
  /// Makes the saved contacts the lists the next build carries histories over from, as if they
  /// had been built with the grains as they are now in `p` (restoring a checkpoint: the build
  /// then wraps and turns exactly as it would have in the uninterrupted run). Ids not present
  /// are ignored.
  void seed(const Particles<Dim>& p, const std::vector<SavedContact>& pairs, const std::vector<SavedContact>& cross,
            const std::vector<SavedContact>& walls) {
    const std::size_t n = p.size();
    built_ids_ = p.id;
    std::vector<std::uint32_t> index(p.id_bound(), absent);
    for (std::size_t i = 0; i < n; ++i) index[p.id[i]] = static_cast<std::uint32_t>(i);
    auto at = [&](GrainId id) { return id < index.size() ? index[id] : absent; };
    // rows by the smaller index, as build() lists them (the history then in that grain's frame)
    std::vector<std::vector<std::pair<std::uint32_t, History>>> rows(n), wall_rows(n);
    for (const auto& c : pairs) {
      std::uint32_t i = at(c.a), j = at(c.b);
      if (i == absent || j == absent) continue;
      History h = c.h;
      if (i > j) {
        std::swap(i, j);
        if constexpr (requires(History& v) { v.flip(); }) h.flip();
      }
      rows[i].emplace_back(j, h);
    }
    for (const auto& c : walls)
      if (at(c.a) != absent) wall_rows[at(c.a)].emplace_back(c.b, c.h);
    auto fill = [&](const auto& r, std::vector<std::uint32_t>& off, std::vector<std::uint32_t>& idx, std::vector<History>& hist) {
      off.assign(n + 1, 0);
      idx.clear();
      hist.clear();
      for (std::size_t i = 0; i < n; ++i) {
        for (const auto& [j, h] : r[i]) {
          idx.push_back(j);
          hist.push_back(h);
        }
        off[i + 1] = static_cast<std::uint32_t>(idx.size());
      }
    };
    fill(rows, offset, neighbor, history);
    fill(wall_rows, wall_offset, wall_index, wall_history);
    cross_i.clear();
    cross_j.clear();
    cross_history.clear();
    for (const auto& c : cross)
      if (at(c.a) != absent && at(c.b) != absent) {
        cross_i.push_back(at(c.a));
        cross_j.push_back(at(c.b));
        cross_history.push_back(c.h);
      }
  }

  /// The wedge pairs as (real id, imaged id), sorted; for tests.
  std::vector<std::pair<GrainId, GrainId>> cross_id_pairs(const Particles<Dim>& p) const {
    std::vector<std::pair<GrainId, GrainId>> out;
    for (std::size_t k = 0; k < cross_i.size(); ++k) out.emplace_back(p.id[cross_i[k]], p.id[cross_j[k]]);
    std::sort(out.begin(), out.end());
    return out;
  }

private:
  double skin_ = 0.0;
  std::size_t builds_ = 0;
  std::array<int, Dim> nc_{};
  VecD cell_size_ = VecD::Zero();
  VecD grid_lo_ = VecD::Zero();
  std::vector<std::uint32_t> cell_start_, cell_of_, order_, fill_;
  std::vector<GrainId> old_ids_, built_ids_;
  std::vector<std::uint32_t> old_offset_, old_neighbor_, old_wall_offset_, old_wall_index_, old_index_of_id_;
  std::vector<History> old_history_, old_wall_history_;
  std::vector<std::uint32_t> old_cross_i_, old_cross_j_;
  std::vector<History> old_cross_history_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> old_cross_key_;  // (real id, imaged id) -> k
  std::vector<std::int8_t> wrap_by_id_;  // wedge angles each grain was turned by at this build

  int wrap_of(GrainId id) const { return id < wrap_by_id_.size() ? wrap_by_id_[id] : 0; }

  // Turns the grains that left the wedge back into it (position, velocity, spin).
  void wrap_into_wedge(Particles<Dim>& p) {
    wrap_by_id_.assign(wedge.active() ? p.id_bound() : 0, 0);
    if (!wedge.active()) return;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int k = wedge.sector(p.position[i]);
      if (k == 0) continue;
      p.position[i] = wedge.rotate_point(p.position[i], -k);
      p.velocity[i] = wedge.rotate_vector(p.velocity[i], -k);
      p.spin[i] = wedge.rotate_vector(p.spin[i], -k);
      if (wedge.sector(p.position[i]) != 0) {  // rounding at a side: put it on the side phi = 0
        const Vec<3> u = p.position[i] - Vec<3>{wedge.axis_x, wedge.axis_y, 0.0};
        p.position[i] = Vec<3>{wedge.axis_x + std::hypot(u[0], u[1]), wedge.axis_y, p.position[i][2]};
      }
      wrap_by_id_[p.id[i]] = static_cast<std::int8_t>(-k);
    }
  }

  void index_old_cross() {
    old_cross_key_.clear();
    for (std::size_t k = 0; k < old_cross_i_.size(); ++k)
      old_cross_key_.emplace_back(pair_key(old_ids_[old_cross_i_[k]], old_ids_[old_cross_j_[k]]),
                                  static_cast<std::uint32_t>(k));
    std::sort(old_cross_key_.begin(), old_cross_key_.end());
  }
  static std::uint64_t pair_key(GrainId a, GrainId b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

  // The history of the contact between grain x and the image of grain y rotated by s wedge
  // angles (s = 0: the grain itself), in x's frame. The same contact was listed at the last
  // build with the relation s + wrap(y) - wrap(x) (both grains may have been turned since):
  // 0 as an ordinary pair, -1 as a wedge pair (x real), +1 as a wedge pair (y real; its history
  // was in y's frame, which is x's turned by one wedge angle, and of the opposite sign).
  History carried_history(GrainId x, GrainId y, int s) const {
    const int was = s + wrap_of(y) - wrap_of(x);
    History h{};
    if (was == 0) {
      h = old_pair_history(x, y);
    } else if (was == -1 || was == 1) {
      const std::uint64_t key = was == -1 ? pair_key(x, y) : pair_key(y, x);
      auto it = std::lower_bound(old_cross_key_.begin(), old_cross_key_.end(), std::make_pair(key, std::uint32_t{0}));
      if (it == old_cross_key_.end() || it->first != key) return History{};
      h = old_cross_history_[it->second];
      if (was == 1) {
        rotate_history(h, wedge, 1);
        if constexpr (requires(History& v) { v.flip(); }) h.flip();
      }
    } else {
      return History{};
    }
    rotate_history(h, wedge, wrap_of(x));
    return h;
  }

  // Every grain near the side phi = angle: its image turned by -angle lies across the side
  // phi = 0; the grains of the cells around the image that touch it form the wedge pairs.
  void build_cross_pairs(const Particles<Dim>& p, double r_max, bool had_old) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      const VecD& xj = p.position[j];
      const double reach = p.radius[j] + r_max + skin_;
      if (wedge.side_distance(xj, 1) >= reach) continue;
      const VecD y = wedge.rotate_point(xj, -1);
      const std::array<int, Dim> cy = coords(cell_index(y));
      for_each_neighbor_cell(cy, [&](std::size_t c) {
        for (std::uint32_t i = cell_start_[c]; i < cell_start_[c + 1]; ++i) {
          const double rc = p.radius[i] + p.radius[j] + skin_;
          if ((p.position[i] - y).squaredNorm() < rc * rc) {
            cross_i.push_back(i);
            cross_j.push_back(static_cast<std::uint32_t>(j));
          }
        }
      });
    }
    // a deterministic order: by real grain, then imaged grain
    std::vector<std::uint32_t> ord(cross_i.size());
    for (std::size_t k = 0; k < ord.size(); ++k) ord[k] = static_cast<std::uint32_t>(k);
    std::sort(ord.begin(), ord.end(), [&](std::uint32_t a, std::uint32_t b) {
      return cross_i[a] != cross_i[b] ? cross_i[a] < cross_i[b] : cross_j[a] < cross_j[b];
    });
    std::vector<std::uint32_t> ci(ord.size()), cj(ord.size());
    cross_history.resize(ord.size());
    for (std::size_t k = 0; k < ord.size(); ++k) {
      ci[k] = cross_i[ord[k]];
      cj[k] = cross_j[ord[k]];
      cross_history[k] = had_old ? carried_history(p.id[ci[k]], p.id[cj[k]], -1) : History{};
    }
    cross_i.swap(ci);
    cross_j.swap(cj);
  }

  std::uint32_t cell_index(const VecD& x) const {
    std::size_t idx = 0;
    for (int k = Dim - 1; k >= 0; --k) {
      int c = static_cast<int>(std::floor((x[k] - grid_lo_[k]) / cell_size_[k]));
      c = std::clamp(c, 0, nc_[k] - 1);
      idx = idx * static_cast<std::size_t>(nc_[k]) + static_cast<std::size_t>(c);
    }
    return static_cast<std::uint32_t>(idx);
  }

  std::array<int, Dim> coords(std::size_t idx) const {
    std::array<int, Dim> c{};
    for (int k = 0; k < Dim; ++k) {
      c[k] = static_cast<int>(idx % static_cast<std::size_t>(nc_[k]));
      idx /= static_cast<std::size_t>(nc_[k]);
    }
    return c;
  }

  // Visits each cell adjacent to c (and c) once. A periodic direction with fewer than 3
  // cells wraps onto itself: its offsets are 0, +1 (2 cells) or 0 (1 cell), not -1, 0, +1.
  template <class F>
  void for_each_neighbor_cell(const std::array<int, Dim>& c, F&& f) const {
    std::array<int, Dim> o{}, o_lo{}, o_hi{};
    for (int k = 0; k < Dim; ++k) {
      const bool short_period = period[k] > 0.0 && nc_[k] < 3;
      o_lo[k] = short_period ? 0 : -1;
      o_hi[k] = short_period ? nc_[k] - 1 : 1;
    }
    o = o_lo;
    for (;;) {
      std::size_t idx = 0;
      bool ok = true;
      for (int k = Dim - 1; k >= 0; --k) {
        int q = c[k] + o[k];
        if (q < 0 || q >= nc_[k]) {
          if (period[k] > 0.0) q = (q + nc_[k]) % nc_[k];
          else { ok = false; break; }
        }
        idx = idx * static_cast<std::size_t>(nc_[k]) + static_cast<std::size_t>(q);
      }
      if (ok) f(idx);
      int k = 0;
      while (k < Dim && ++o[k] > o_hi[k]) { o[k] = o_lo[k]; ++k; }
      if (k == Dim) break;
    }
  }

  History old_pair_history(GrainId a, GrainId b) const {
    if (a >= old_index_of_id_.size() || b >= old_index_of_id_.size()) return History{};
    std::uint32_t oa = old_index_of_id_[a], ob = old_index_of_id_[b];
    if (oa == absent || ob == absent) return History{};
    const bool swapped = oa > ob;
    if (swapped) std::swap(oa, ob);
    for (std::uint32_t k = old_offset_[oa]; k < old_offset_[oa + 1]; ++k)
      if (old_neighbor_[k] == ob) {
        History h = old_history_[k];
        if (swapped) {
          if constexpr (requires(History& x) { x.flip(); }) h.flip();
        }
        return h;
      }
    return History{};
  }

  History old_wall_history(GrainId a, std::uint32_t w) const {
    if (a >= old_index_of_id_.size()) return History{};
    const std::uint32_t oa = old_index_of_id_[a];
    if (oa == absent || old_wall_offset_.size() != old_ids_.size() + 1) return History{};
    for (std::uint32_t k = old_wall_offset_[oa]; k < old_wall_offset_[oa + 1]; ++k)
      if (old_wall_index_[k] == w) return old_wall_history_[k];
    return History{};
  }
};

/// Brute-force reference: every pair (smaller id first) closer than r_i + r_j + skin
/// (minimum image across the periodic sides of `domain`), sorted. O(N^2); for tests.
template <int Dim>
std::vector<std::pair<GrainId, GrainId>> brute_force_pairs(const Particles<Dim>& p, const Domain<Dim>& domain,
                                                           double skin) {
  std::vector<std::pair<GrainId, GrainId>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec<Dim> d = p.position[i] - p.position[j];
      for (int k = 0; k < Dim; ++k)
        if (domain.periodic[k]) d[k] -= domain.length(k) * std::nearbyint(d[k] / domain.length(k));
      const double rc = p.radius[i] + p.radius[j] + skin;
      if (d.squaredNorm() < rc * rc) out.emplace_back(std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]));
    }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sinkhole::dem
