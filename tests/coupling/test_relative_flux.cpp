// The Darcy-consistent closure on the relative flux (DarcyCouplingSettings::relative_flux): Darcy's
// law written for the water's flux relative to the grains, q - n v_p = -k grad(phi), so the seepage
// force per unit bulk volume is gamma_w (i - n v_p / k). A bed at rest keeps the seepage force to
// the bit; grains moving through still water slow at the rate Darcy's law gives (and so a bed
// sinks at v = k (G_s - 1)(1 - n) / n), where the plain closure lets them go on undamped.
#include <doctest/doctest.h>

#include "bed.hpp"

using namespace sinkhole;
using namespace sinkhole::coupling;

namespace {
using Coupling = DarcyCoupling<Cartesian<3>, DarcyConsistent>;

Coupling::Settings settings(bool relative, double k0 = 0.025) {
  Coupling::Settings cs;
  cs.law = {k0, 0.4};
  cs.porosity.periodic = {true, true, false};
  cs.relative_flux = relative;
  cs.warn = [](const std::string&) {};
  return cs;
}

// A periodic BCC bed (4 x 4 x 6 unit cells, neighbours 5% apart) in still water (uniform total head),
// no gravity, every grain given the same horizontal speed v0 at t = 0; returns each grain's speed
// over v0 after `seconds`, and the cell porosity it saw (cells one unit cell high, two across:
// the lattice's translation along x leaves every cell's porosity as it was).
struct Glide {
  std::vector<double> ratio, porosity;
  std::vector<bool> interior;  // the grain's cell is a unit cell or more inside the bed's faces
};

Glide glide(bool relative, double seconds, double k0 = 0.025) {
  const int m = 4, layers = 6;
  const double a = bed::a, L = m * a, H = 2.0 * layers * a, z0 = 0.5 * layers * a, v0 = 1e-3;
  auto law = dem::table_5_1_law<3>();
  law.normal.kn = law.tangential.ks = 1e3;
  dem::SystemSettings ss;
  ss.threads = 1;
  ss.local_damping = 0.0;
  dem::System<3> sys(law, law, dem::Domain<3>::box({0, 0, 0}, {L, L, H}, {true, true, false}), ss);
  for (int l = 0; l < layers; ++l)  // an exact BCC lattice (no jitter: no grains touch)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        for (double o : {0.25, 0.75}) sys.add_grain(Vec<3>((i + o) * a, (j + o) * a, z0 + (l + o) * a), bed::r, bed::rho_s);
  for (auto& v : sys.particles().velocity) v = Vec<3>(v0, 0, 0);
  sys.structure_changed();
  sys.set_time_step(sys.auto_time_step());
  auto flow = bed::column(L, H, 2, 2 * layers, 0.0);  // total head 0 at both ends: no flow
  auto cs = settings(relative, k0);
  cs.buoyancy = false;  // no gravity either: the glide stays horizontal
  Coupling fluid(flow, cs);
  advance(sys, fluid, seconds);
  Glide g;
  const auto& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t c = flow.locate(p.position[i]);
    const double zc = flow.grid().cell_centre_cartesian(c).z();
    g.ratio.push_back(p.velocity[i].x() / v0);
    g.porosity.push_back(fluid.closure_porosity()[c]);
    g.interior.push_back(zc > z0 + 1.5 * a && zc < z0 + (layers - 1.5) * a);
  }
  return g;
}
}  // namespace

TEST_CASE("relative_flux_leaves_a_bed_at_rest_its_seepage_force_to_the_bit") {
  dem::Particles<3> p;
  bed::bcc(6, 8, [&](const Vec<3>& x) { p.add(x, bed::r, bed::rho_s); });
  const double L = 6 * bed::a, H = 8 * bed::a;
  Vec<3> f[2];
  for (int relative = 0; relative < 2; ++relative) {
    auto flow = bed::column(L, H, 4, 5, 0.3 * H);
    Coupling fluid(flow, settings(relative != 0));
    const auto& rep = fluid.exchange(p, 0.0);
    f[relative] = fluid.total_drag(p);
    if (relative) CHECK(rep.max_relaxation_rate > 10.0);  // gamma_w n / (k rho_s (1 - n)): about 100 1/s here
    else CHECK(rep.max_relaxation_rate == 0.0);
  }
  CHECK(f[1].z() == f[0].z());
  CHECK(f[1].x() == f[0].x());
}

TEST_CASE("relative_flux_damps_a_gliding_bed_at_gamma_w_n_over_k_rho_s_1_minus_n_so_a_bed_sinks_at_k_Gs_minus_1_1_minus_n_over_n") {
  // Per unit bulk volume the water's drag on grains moving at v through still water is
  // gamma_w n v / k (Darcy's law on the relative flux -n v), carried by a solid fraction 1 - n of
  // density rho_s: each grain's speed decays as exp(-lambda t) with lambda = gamma_w n /
  // (k rho_s (1 - n)) -- about 91 1/s in this bed -- and under its buoyant weight a bed sinks at
  // g (G_s - 1)/G_s / lambda = k (G_s - 1)(1 - n)/n (one-dimensional sedimentation). The closure
  // shares a cell's force by the grains whose centres lie in it (share = V_cell / sum V_p), which
  // is 1/(1 - n) to within the lattice's jitter.
  const double t = 0.02;
  const Glide g = glide(true, t);
  const auto law = settings(true).law;
  const double gamma_w = 9810.0;
  double worst = 0.0, lambda_mean = 0.0;
  int interior = 0;
  for (std::size_t i = 0; i < g.ratio.size(); ++i) {
    if (!g.interior[i]) continue;
    const double n = g.porosity[i], lambda = gamma_w * n / (law.conductivity(n) * bed::rho_s * (1.0 - n));
    worst = std::max(worst, std::abs(g.ratio[i] / std::exp(-lambda * t) - 1.0));
    lambda_mean += lambda;
    ++interior;
  }
  REQUIRE(interior >= 64);
  lambda_mean /= interior;
  const double Gs = bed::rho_s / 1000.0, a = bed::a, n = 1.0 - 2.0 * dem::sphere_volume(bed::r) / (a * a * a);
  const double lambda = gamma_w * n / (law.conductivity(n) * bed::rho_s * (1.0 - n));  // the lattice's: 91 1/s
  MESSAGE(interior << " interior grains: lambda " << lambda_mean << " 1/s, v / v0 after " << t << " s within " << worst
                   << " of exp(-lambda t) = " << std::exp(-lambda_mean * t) << "; the sinking speed g (G_s - 1)/G_s / lambda = "
                   << constants::gravity * (Gs - 1) / Gs / lambda_mean << " m/s");
  CHECK(lambda_mean == doctest::Approx(lambda).epsilon(0.01).scale(0));
  CHECK(worst < 0.005);
  // the bed-at-rest closure: nothing damps the glide
  const Glide plain = glide(false, t);
  for (double r : plain.ratio) CHECK(r == doctest::Approx(1.0).epsilon(1e-9).scale(0));
}

TEST_CASE("relative_flux_too_stiff_for_the_time_step_is_a_clear_error") {
  // k0 = 1e-7 m/s (a silt) damps 1.5 mm grains at about 3e7 1/s: no explicit step of 1e-5 s follows that
  REQUIRE_THROWS_WITH_AS(glide(true, 0.001, 1e-7), doctest::Contains("relative_flux damps grains"), Error);
  auto flow = bed::column(0.01, 0.01, 2, 2, 0.0);
  auto cs = settings(true);
  cs.forchheimer = 1.75;
  REQUIRE_THROWS_WITH_AS(Coupling(flow, cs), doctest::Contains("does not combine with the Forchheimer law"), Error);
  DarcyCouplingSettings<3> ergun;
  ergun.relative_flux = true;
  ergun.warn = [](const std::string&) {};
  REQUIRE_THROWS_WITH_AS((DarcyCoupling<Cartesian<3>, ErgunWenYu>(flow, ergun)), doctest::Contains("needs the Darcy-consistent closure"),
                         Error);
}
