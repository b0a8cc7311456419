#pragma once
// A settled packing for the benchmarks: touching grains (overlap 1e-7 d) on a slightly
// jittered square (2D) / simple-cubic (3D) lattice on a floor with periodic sides, with the
// peers' contacts (kn = ks = 1e8 N/m, mu = 0.5, dashpots with restitution 0.5) and PFC local
// damping 0.7, settled under gravity until its contact count holds still (settle()). The step's
// cost follows the contact count, so the state must not change while it is timed: relaxed 400
// steps at local damping 0.1 (the benchmark until 2026-12-22), the 3D lattice held 1.97
// contacts per grain and gained contacts for about 5,000 steps more (to 2.6), so a run's rate
// depended on its iteration count and the 2-thread case, run for more steps, was timed on a
// denser state than the 1-thread one. At damping 0.7 it settles in about 2,000 steps (3D:
// 2.92 contacts per grain, coordination 5.8) and stays; the damping's cost does not depend on
// its value. settled_packing() settles once per (Dim, N, wedge) in a process, with 2 threads
// (1 and 2 threads give the same bits), and hands out copies with the asked thread count.
// With `wedge` (3D) the same lattice fills the quarter x, y >= 0 of a 90 deg wedge about the
// vertical axis through the origin (rotationally periodic sides; walls at x, y = width).
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "sinkhole/dem.hpp"

namespace sinkhole::bench {

inline constexpr double settle_damping = 0.7;

/// Steps in chunks of 500 until the contact count changes by less than 0.1% over a chunk
/// (at least 2,000 steps); refuses a lattice that has not settled in 40,000.
template <int Dim>
void settle(dem::System<Dim>& sys) {
  dem::Gravity<Dim> g;
  std::size_t before = sys.contact_count();
  for (int steps = 500; steps <= 40000; steps += 500) {
    sys.run(500, g);
    const std::size_t now = sys.contact_count();
    const double change = std::abs(static_cast<double>(now) - static_cast<double>(before));
    if (steps >= 2000 && change <= 1e-3 * static_cast<double>(now)) return;
    before = now;
  }
  throw std::runtime_error("settled_packing: the lattice of " + std::to_string(sys.particles().size()) +
                           " grains did not settle in 40,000 steps");
}

template <int Dim>
dem::System<Dim> lattice_packing(std::size_t n, bool wedge) {
  using VecD = Vec<Dim>;
  const double r = 0.75e-3, d = 2 * r;
  const double spacing = (1.0 - 1e-7) * d;
  // a box roughly square in the horizontal, columns of grains up to height ~ width
  const int side = static_cast<int>(std::ceil(std::pow(static_cast<double>(n), 1.0 / Dim)));
  const double width = side * spacing;
  dem::SystemSettings s;
  s.threads = 2;
  s.local_damping = settle_damping;
  VecD lo = VecD::Zero(), hi = VecD::Constant(width);
  hi[Dim - 1] = 4.0 * width;
  std::array<bool, Dim> per{};
  per.fill(true);
  per[Dim - 1] = false;
  auto law = dem::peers_law<Dim>();
  const auto domain = wedge ? dem::Domain<Dim>::wedge_about(0.5 * constants::pi, 0.0, 0.0) : dem::Domain<Dim>::box(lo, hi, per);
  dem::System<Dim> sys(law, law, domain, s);
  sys.add_wall(dem::Wall<Dim>::plane(VecD::Zero(), VecD::Unit(Dim - 1)));
  if (wedge)
    for (int a = 0; a + 1 < Dim; ++a) sys.add_wall(dem::Wall<Dim>::plane(hi, -VecD::Unit(a)));
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> jitter(-1e-8 * r, 1e-8 * r);
  sys.particles().reserve(n);
  std::size_t k = 0;
  for (int layer = 0; k < n; ++layer) {
    std::array<int, Dim> c{};
    for (;;) {
      VecD x;
      for (int a = 0; a < Dim - 1; ++a) x[a] = (c[a] + 0.5) * spacing + jitter(rng);
      x[Dim - 1] = r * (1.0 - 1e-7) + layer * spacing;
      if (k < n) sys.add_grain(x, r, 2650.0);
      ++k;
      int a = 0;
      while (a < Dim - 1 && ++c[a] >= side) { c[a] = 0; ++a; }
      if (a == Dim - 1) break;
    }
  }
  sys.set_time_step(sys.auto_time_step());
  settle(sys);
  return sys;
}

/// A copy of the settled lattice of n grains, stepping on `threads` OpenMP threads.
template <int Dim>
dem::System<Dim> settled_packing(std::size_t n, int threads, bool wedge = false) {
  static std::map<std::pair<std::size_t, bool>, dem::System<Dim>> settled;
  auto it = settled.find({n, wedge});
  if (it == settled.end()) it = settled.emplace(std::pair{n, wedge}, lattice_packing<Dim>(n, wedge)).first;
  dem::System<Dim> sys = it->second;
  dem::SystemSettings s = sys.settings();
  s.threads = threads;
  sys.set_settings(s);
  dem::Gravity<Dim> g;
  sys.step(g);  // the neighbour rebuild set_settings asks for, outside the timed loop
  return sys;
}

}  // namespace sinkhole::bench
