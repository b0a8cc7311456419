// DEM validation (label validation; short variants in test_silo.cpp, test_column.cpp,
// test_jamming.cpp). Issue 3's list:
//  - a settled column with periodic sides: sigma_z = rho_s g (1 - n)(h_s - z) (Fig. 7.6a) within
//    10%; the energy balance of dropping it onto the floor closes to 1%;
//  - a poured heap with EPSD rolling resistance (Ai et al. 2011 type C, mu_r = 0.2): 36 +/- 4 deg;
//  - dry discharge of a flat-bottom silo, sweeps of five (2D) and four (3D) openings, Beverloo fit with C, k and the
//    exponent free: 1.5 +/- 0.2 (2D slot), 2.5 +/- 0.25 (3D orifice); C against Eq. 5.8's range;
//  - jamming over 5 seeds: 3D no sustained discharge at D/d = 2.5, sustained (median) at 6;
//    2D sustained (median) at D/d = 8.
// Soft contacts (kn = 2e3 N/m for 3 mm grains, kn / (m g / d) = 1.6e4) keep the whole file near
// ten minutes on one core; silo_scene.hpp gives the argument. Results print as MESSAGEs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "validation_helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::validation;

namespace {
// The free fit (exponent, k, C' all fitted), and in C_beverloo the dimensionless C of the fit
// with the exponent held at Beverloo's (2.5 in 3D, 1.5 in 2D), the one Nedderman's 0.55-0.65
// refers to.
template <int Dim>
BeverlooFit sweep(const SiloSetup& base, const std::vector<double>& openings, double& C_beverloo) {
  SiloSetup s = base;
  const SiloBed<Dim> bed = pack_silo<Dim>(s);
  std::vector<double> D, W;
  std::ostringstream log;
  for (double o : openings) {
    s.opening = o;
    const SiloResult r = discharge_silo(bed, s);
    log << " D/d " << o << ": " << r.rate << " kg/s" << (r.steady ? "" : " (not steady)") << ";";
    CHECK_MESSAGE(r.steady, "D/d = " << o << " in " << Dim << "D: no steady discharge");
    if (!r.steady) continue;
    D.push_back(o * s.d);
    W.push_back(r.rate);
  }
  REQUIRE(D.size() >= 4);
  const BeverlooFit f = fit_beverloo(D, W, s.d);
  const BeverlooFit held = fit_beverloo(D, W, s.d, 3.0, Dim == 3 ? 2.5 : 1.5);
  const double scale = bed.bulk_density * std::sqrt(constants::gravity) * (Dim == 2 ? s.d : 1.0);
  C_beverloo = held.C / scale;
  MESSAGE(Dim << "D silo (" << bed.system.size() << " grains):" << log.str() << " fit exponent " << f.beta
               << ", k " << f.k << ", C " << f.C / scale << ", rms log residual " << f.rms << "; exponent held at "
               << held.beta << ": k " << held.k << ", C " << C_beverloo << ", rms " << held.rms);
  return f;
}

template <int Dim>
std::vector<SiloBed<Dim>> beds(SiloSetup s, int seeds) {
  std::vector<SiloBed<Dim>> b;
  for (int k = 1; k <= seeds; ++k) {
    s.seed = static_cast<std::uint64_t>(k);
    b.push_back(pack_silo<Dim>(s));
  }
  return b;
}
}  // namespace

TEST_CASE("validation_settled_column_stress_fig_7_6a_and_energy_balance") {
  ColumnSetup c;
  c.side = 8.0;
  c.height = 30.0;
  const ColumnResult r = settle_column(c);
  double worst = 0.0;
  for (std::size_t k = 0; k < r.z.size(); ++k) {
    if (r.z[k] > r.surface - 3.0 * c.d) continue;
    worst = std::max(worst, std::abs(r.sigma[k] / r.sigma_theory[k] - 1.0));
  }
  MESSAGE("column: " << r.grains << " grains, n = " << r.porosity << ", h_s = " << r.surface
                     << " m, worst stress error " << worst << ", energy residual "
                     << r.balance_drift / r.external_work << " of the work " << r.external_work << " J");
  CHECK(worst < 0.10);
  CHECK(std::abs(r.balance_drift) < 0.01 * r.external_work);
  CHECK(r.external_work == doctest::Approx(r.potential_drop).epsilon(1e-3));
}

TEST_CASE("validation_poured_heap_angle_of_repose_with_epsd_rolling") {
  HeapSetup h;  // base 24 d, depth 4 d, 800 grains poured in 2 s
  h.mu_r = 0.2;
  const HeapResult r = pour_heap(h);
  MESSAGE("heap: " << r.angle << " deg (flanks " << r.left << ", " << r.right << "), height " << r.height / h.d
                   << " d, " << r.grains << " of " << r.poured << " grains");
  CHECK(r.angle == doctest::Approx(36.0).epsilon(4.0 / 36.0));
}

TEST_CASE("validation_silo_2d_slot_beverloo_exponent") {
  SiloSetup s;
  s.width = 72.0;
  s.height = 64.0;
  s.duration = 0.6;
  s.window_fraction = 0.35;  // the fill must stay above ~2 D
  double C = 0.0;
  const BeverlooFit f = sweep<2>(s, {9.0, 12.0, 15.0, 18.0, 21.0}, C);
  CHECK(f.beta == doctest::Approx(1.5).epsilon(0.2 / 1.5));
}

TEST_CASE("validation_silo_3d_orifice_beverloo_exponent") {
  SiloSetup s;
  // openings from D/d = 6 (D/d = 5 with mu = 0.5 flows in bursts), in a box at least 2 D wide,
  // filled so that the fill stays above D until the window closes. Over D/d = 8-14 alone the
  // free fit's exponent and k trade off: at 1.5% rate scatter it lands in 2.5 +/- 0.25 in 64% of
  // draws, with D/d = 6 added in 99% (docs/silo.md, "The 3D fit is fragile")
  s.width = 30.0;
  s.height = 24.0;
  s.duration = 0.35;
  s.window_fraction = 0.35;
  double C = 0.0;
  const BeverlooFit f = sweep<3>(s, {6.0, 8.0, 10.0, 12.0, 14.0}, C);
  CHECK(f.beta == doctest::Approx(2.5).epsilon(0.25 / 2.5));
  CHECK(C > 0.4);  // Nedderman's 0.55-0.65 (the exponent held at 2.5), with a margin for the free k
  CHECK(C < 0.8);
}

TEST_CASE("validation_jamming_over_five_seeds") {
  SiloSetup s;
  s.width = 14.0;
  s.height = 10.0;
  s.duration = 0.4;
  const auto b3 = beds<3>(s, 5);
  const JamStatistics small = jam_statistics(b3, s, 2.5);
  const JamStatistics wide = jam_statistics(b3, s, 6.0);
  SiloSetup s2 = s;
  s2.width = 30.0;
  s2.height = 24.0;
  const auto b2 = beds<2>(s2, 5);
  const JamStatistics slot = jam_statistics(b2, s2, 8.0);
  MESSAGE("jamming: 3D D/d 2.5 sustained " << small.sustained_count() << "/5, 3D D/d 6 " << wide.sustained_count()
                                           << "/5, 2D D/d 8 " << slot.sustained_count() << "/5");
  CHECK(small.sustained_count() == 0);
  CHECK(wide.median_sustained());
  CHECK(slot.median_sustained());
}
