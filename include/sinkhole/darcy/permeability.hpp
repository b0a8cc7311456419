#pragma once
// Per-cell permeability from porosity for the grid: k(e) = k0 f(e) / f(e0), f(e) = e^3 / (1 + e),
// e = n / (1 - n) (Section 5.2.3 and Sec. 7.3.2: "the permeability is proportional to
// e^3/(1+e)"), with the raw kernels of core/void_ratio.hpp that analytical/permeability.hpp
// (Kozeny-Carman, Eq. 3.4/7.14, Boost.Units) also uses.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "../core/error.hpp"
#include "../core/void_ratio.hpp"

namespace sinkhole::darcy {

/// The porosity law of a cell: k = k0 f(e(n)) / f(e(n0)) with n clamped to [n_min, n_max].
/// Defaults: n in [0.20, 0.90]. Below 0.2 no sand packing exists (densest random packing of
/// spheres is ~0.36, of mixed sands ~0.25); above 0.9 a cell is an open void where Darcy's law
/// no longer holds and k(e) grows without bound (f ~ e^2). Clamped cells are counted.
struct PorosityLaw {
  double k0 = 0.074;  // m/s, reference conductivity at n0 (Sec. 7.3.2 calibration)
  double n0 = 0.4;    // reference porosity
  double n_min = 0.20;
  double n_max = 0.90;

  void validate() const {
    require(k0 > 0 && std::isfinite(k0), "PorosityLaw: k0 must be > 0");
    require(n0 > 0 && n0 < 1, "PorosityLaw: n0 must lie in (0, 1)");
    require(n_min > 0 && n_max < 1 && n_min < n_max, "PorosityLaw: need 0 < n_min < n_max < 1");
  }
  /// k(n) without clamping bookkeeping; n must already be in (0, 1).
  double conductivity(double n) const {
    return k0 * kozeny_carman_shape(void_ratio_of(n)) / kozeny_carman_shape(void_ratio_of(n0));
  }
};

/// Result of applying the porosity law over a field.
struct PorosityUpdate {
  std::size_t clamped_low = 0;   // cells with n < n_min (set to n_min)
  std::size_t clamped_high = 0;  // cells with n > n_max (set to n_max)
  std::size_t clamped() const { return clamped_low + clamped_high; }
  /// A one-line warning when cells were clamped; empty otherwise.
  std::string warning() const {
    if (clamped() == 0) return {};
    return "darcy: porosity clamped in " + std::to_string(clamped()) + " cells (" +
           std::to_string(clamped_low) + " below n_min, " + std::to_string(clamped_high) +
           " above n_max)";
  }
};

/// k[c] = law(clamp(n[c])) for every cell. A NaN porosity is an error naming the cell.
inline PorosityUpdate conductivity_from_porosity(const std::vector<double>& porosity,
                                                 const PorosityLaw& law, std::vector<double>& k) {
  law.validate();
  PorosityUpdate u;
  k.resize(porosity.size());
  const double f0 = kozeny_carman_shape(void_ratio_of(law.n0));
  for (std::size_t c = 0; c < porosity.size(); ++c) {
    double n = porosity[c];
    require(!std::isnan(n), "darcy: porosity of cell " + std::to_string(c) + " is NaN");
    if (n < law.n_min) {
      n = law.n_min;
      ++u.clamped_low;
    } else if (n > law.n_max) {
      n = law.n_max;
      ++u.clamped_high;
    }
    k[c] = law.k0 * kozeny_carman_shape(void_ratio_of(n)) / f0;
  }
  return u;
}

}  // namespace sinkhole::darcy
