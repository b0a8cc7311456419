#pragma once
// A quick static packing for the benchmarks: touching grains (overlap 1e-7 d) on a slightly
// jittered square (2D) / simple-cubic (3D) lattice -- coordination 4 / 6, about that of a
// settled bed -- on a floor with periodic sides, relaxed briefly under gravity with the peers'
// physics (kn = ks = 1e8 N/m, mu = 0.5, dashpots with restitution 0.5, PFC local damping 0.1).
// With `wedge` (3D) the same lattice fills the quarter x, y >= 0 of a 90 deg wedge about the
// vertical axis through the origin (rotationally periodic sides; walls at x, y = width).
#include <cmath>
#include <random>

#include "sinkhole/dem.hpp"

namespace sinkhole::bench {

template <int Dim>
dem::System<Dim> settled_packing(std::size_t n, int threads, int relax_steps = 400, bool wedge = false) {
  using VecD = Vec<Dim>;
  const double r = 0.75e-3, d = 2 * r;
  const double spacing = (1.0 - 1e-7) * d;
  // a box roughly square in the horizontal, columns of grains up to height ~ width
  const int side = static_cast<int>(std::ceil(std::pow(static_cast<double>(n), 1.0 / Dim)));
  const double width = side * spacing;
  dem::SystemSettings s;
  s.threads = threads;
  s.local_damping = 0.1;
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
  dem::Gravity<Dim> g;
  sys.run(static_cast<std::size_t>(relax_steps), g);
  return sys;
}

}  // namespace sinkhole::bench
