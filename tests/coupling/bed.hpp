#pragma once
// Shared fixtures of the coupling tests: a periodic BCC bed of 1.5 mm grains and its Darcy column.
#include <cmath>

#include <sinkhole/coupling.hpp>
#include <sinkhole/darcy/flow.hpp>
#include <sinkhole/dem.hpp>

namespace bed {
using namespace sinkhole;

inline constexpr double r = 0.75e-3;           // grain radius (Table 5.1: d = 1.5 mm)
inline constexpr double rho_s = 2650.0;        // kg/m^3 (Table 5.1)
inline constexpr double a = 1.05 * 4 * r / 1.7320508075688772;  // BCC spacing 5% above touching

/// BCC lattice (m x m x layers unit cells, spacing a) with a deterministic jitter of +-2% of a.
template <class Add>
void bcc(int m, int layers, Add&& add) {
  int k = 0;
  for (int l = 0; l < layers; ++l)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        for (int s = 0; s < 2; ++s) {
          ++k;
          const double jx = 0.02 * a * std::sin(1.7 * k), jy = 0.02 * a * std::sin(2.3 * k + 1), jz = 0.02 * a * std::sin(3.1 * k + 2);
          const double o = 0.25 + 0.5 * s;
          add(Vec<3>((i + o) * a + jx, (j + o) * a + jy, (l + o) * a + jz));
        }
}

/// Kozeny–Carman conductivity of Eq. 3.4 (C_s = 2.5, T = sqrt 2, S_s = 6/d): gamma d^2 e^3 / (180 mu (1+e)).
inline double kozeny_carman(double d, double n, double gamma = 9810.0, double mu = 1e-3) {
  const double e = n / (1 - n);
  return gamma * d * d * e * e * e / (180.0 * mu * (1 + e));
}

/// A Cartesian<3> column [0, L] x [0, L] x [z0, z0 + H] with `cx` cells across and `cz` up, a head
/// h_bottom at the bottom and 0 at the top (upward seepage for h_bottom > 0).
inline darcy::Flow<Cartesian<3>> column(double L, double H, int cx, int cz, double h_bottom, darcy::PatchId* top = nullptr,
                                        darcy::PatchId* bottom = nullptr, double z0 = 0.0) {
  darcy::Flow<Cartesian<3>> flow(
      darcy::Grid<Cartesian<3>>::uniform(Cartesian<3>{}, {0, 0, z0}, {L, L, z0 + H}, {cx, cx, cz}));
  const auto b = flow.boundary().add_head("inlet", darcy::Side{2, false}, h_bottom);
  const auto t = flow.boundary().add_head("water", darcy::Side{2, true}, 0.0);
  if (top) *top = t;
  if (bottom) *bottom = b;
  return flow;
}
}  // namespace bed
