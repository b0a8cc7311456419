#pragma once
// A shared test medium for the Darcy benchmarks (bench_darcy, accuracy_cost): a porosity field
// n in [0.35, 0.45] of smooth random modes (seed 42) and k = k0 f(e)/f(e0) (Sec. 5.2.3).
#include <random>
#include <vector>

#include <sinkhole/darcy.hpp>

namespace sinkhole::bench {

template <class Coord>
void random_porous_medium(darcy::Flow<Coord>& flow, double k0 = 0.025) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double ph[6];
  for (double& p : ph) p = 6.283 * u(rng);
  std::vector<double> n(flow.size());
  for (std::size_t c = 0; c < flow.size(); ++c) {
    const auto x = flow.grid().cell_centre_cartesian(c);
    double s = 0;
    for (int a = 0; a < Coord::space_dim; ++a) s += std::sin(40.0 * x[a] + ph[a]) * std::sin(13.0 * x[a] + ph[a + 3]);
    n[c] = 0.4 + 0.05 * s / Coord::space_dim;
  }
  flow.set_porosity(n);
  flow.conductivity_from_porosity(darcy::PorosityLaw{k0, 0.4, 0.2, 0.9});
}

}  // namespace sinkhole::bench
