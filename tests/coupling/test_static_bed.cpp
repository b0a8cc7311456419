// Static bed under steady upward seepage: the Darcy-consistent closure's total drag equals the
// seepage force gamma_w i V; what the velocity closures give (with Kozeny–Carman k).
#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

#include "bed.hpp"

using namespace sinkhole;
using namespace sinkhole::coupling;

namespace {
struct Setup {
  int m = 6, layers = 8;
  double L = m * bed::a, H = layers * bed::a;
  dem::Particles<3> p;
  Setup() {
    bed::bcc(m, layers, [&](const Vec<3>& x) { p.add(x, bed::r, bed::rho_s); });
  }
};

template <class Closure>
Vec<3> total_drag(const Setup& s, double dh, double k0, double n0, bool pgf = false, double* n_mean = nullptr) {
  auto flow = bed::column(s.L, s.H, 4, 5, dh);
  typename DarcyCoupling<Cartesian<3>, Closure>::Settings cs;
  cs.law = {k0, n0};
  cs.porosity.periodic = {true, true, false};
  cs.pressure_gradient_force = pgf;
  cs.warn = [](const std::string&) {};
  DarcyCoupling<Cartesian<3>, Closure> fluid(flow, cs);
  const auto& rep = fluid.exchange(s.p, 0.0);
  if (n_mean) {
    double sum = 0, vol = 0;
    for (std::size_t c = 0; c < flow.size(); ++c) {
      sum += fluid.porosity_field().solid[c];
      vol += flow.grid().cell_volume(c);
    }
    *n_mean = 1 - sum / vol;
  }
  const Vec<3> t = fluid.total_drag(s.p);
  CHECK(t.z() == doctest::Approx(rep.total_drag.z()).epsilon(1e-12).scale(0));  // the exchange's own sum
  return t;
}
}  // namespace

TEST_CASE("darcy_consistent_drag_on_a_static_bed_equals_the_seepage_force_gamma_w_i_V") {
  const Setup s;
  const double dh = 0.3 * s.H;  // i = 0.3
  double n = 0;
  const Vec<3> f = total_drag<DarcyConsistent>(s, dh, 0.025, 0.4, false, &n);
  const double seepage = 9810.0 * (dh / s.H) * s.L * s.L * s.H;  // gamma_w i V
  MESSAGE("bed: " << s.p.size() << " grains, porosity " << n << "; drag " << f.z() << " N vs gamma_w i V " << seepage << " N");
  CHECK(f.z() == doctest::Approx(seepage).epsilon(0.005).scale(0));
  // the lattice's porosity varies from cell to cell, so the flow has small lateral components
  CHECK(std::abs(f.x()) < 0.02 * seepage);
  CHECK(std::abs(f.y()) < 0.02 * seepage);
}

TEST_CASE("ergun_drag_with_kozeny_carman_k_is_150_n_over_180_of_the_seepage_force") {
  // Eq. 5.3 with E11: per bulk volume, the drag is beta q = 150 mu (1-n)^2 q / (n^2 d^2), while the
  // Kozeny–Carman seepage force is gamma_w q / k = 180 mu (1-n)^2 q / (n^3 d^2): ratio 150 n / 180.
  // The drag balances the fluid's share n of the pressure gradient (Tsuji's form), so Ergun gives
  // 150/180 of n gamma_w i V; the remaining (1 - n) gamma_w i V is the pressure-gradient force on
  // the grains (option pressure_gradient_force), which the thesis omits.
  const Setup s;
  const double d = 2 * bed::r, dh = 0.02 * s.H;  // i = 0.02: inertial term ~1%
  double n = 0;
  total_drag<DarcyConsistent>(s, dh, 0.025, 0.4, false, &n);
  const double k0 = bed::kozeny_carman(d, n);
  const double seepage = 9810.0 * (dh / s.H) * s.L * s.L * s.H;
  const double ergun = total_drag<ErgunWenYu>(s, dh, k0, n, false).z() / seepage;
  const double gidaspow = total_drag<Gidaspow>(s, dh, k0, n, false).z() / seepage;
  const double ergun_pgf = total_drag<ErgunWenYu>(s, dh, k0, n, true).z() / seepage;
  const double stokes = total_drag<Stokes>(s, dh, k0, n, false).z() / seepage;
  const double white = total_drag<White>(s, dh, k0, n, false).z() / seepage;
  const double difelice = total_drag<DiFelice>(s, dh, k0, n, false).z() / seepage;
  MESSAGE("drag / seepage force at n = " << n << ", i = 0.02, KC k = " << k0 << " m/s: Ergun " << ergun
                                         << " (150 n/180 = " << 150 * n / 180 << "), Gidaspow " << gidaspow
                                         << ", Ergun + pressure-gradient force " << ergun_pgf << " (1 - n/6 = "
                                         << 1 - n / 6 << "), Stokes " << stokes << ", White " << white
                                         << ", Di Felice " << difelice);
  CHECK(ergun == doctest::Approx(150 * n / 180).epsilon(0.05).scale(0));
  CHECK(gidaspow == doctest::Approx(ergun).epsilon(1e-9).scale(0));  // E11: same dense branch
  CHECK(ergun_pgf == doctest::Approx(1 - n / 6).epsilon(0.05).scale(0));
  CHECK(stokes < 0.1);  // an isolated sphere's drag ignores the hindrance of its neighbours
}

TEST_CASE("with_forchheimer_the_darcy_consistent_drag_is_still_gamma_w_i_V_and_the_flow_follows_ergun") {
  // The seepage force is the head the water loses, whatever the flow law; the flow through the
  // bed falls below Darcy's by the closed-form root of i = q/k + b q^2 (i = 0.3, k0 = 0.025 m/s:
  // b q^2 is about a fifth of the loss).
  const Setup s;
  const double dh = 0.3 * s.H, i = dh / s.H;
  double flows[2]{}, drags[2]{}, n_mean = 0.0;
  for (int law = 0; law < 2; ++law) {
    darcy::PatchId bottom = -1;
    auto flow = bed::column(s.L, s.H, 4, 5, dh, nullptr, &bottom);
    DarcyCoupling<Cartesian<3>, DarcyConsistent>::Settings cs;
    cs.law = {0.025, 0.4};
    cs.porosity.periodic = {true, true, false};
    cs.forchheimer = law ? 1.75 : 0.0;
    cs.warn = [](const std::string&) {};
    DarcyCoupling<Cartesian<3>, DarcyConsistent> fluid(flow, cs);
    const auto& rep = fluid.exchange(s.p, 0.0);
    CHECK(rep.flow_passes == (law ? rep.flow_passes : 1));
    if (law) CHECK(rep.flow_passes > 2);
    flows[law] = -flow.patch_outflow(bottom) / (s.L * s.L);
    drags[law] = fluid.total_drag(s.p).z();
    double nsum = 0.0;
    for (double n : fluid.closure_porosity()) nsum += n;
    n_mean = nsum / static_cast<double>(flow.size());
  }
  const double seepage = 9810.0 * i * s.L * s.L * s.H;
  const double k = flows[0] / i;  // the bed's effective linear conductivity
  const double b = darcy::ergun_inertial_coefficient(n_mean, 2 * bed::r);
  const double q = 2 * i / (1 / k + std::sqrt(1 / (k * k) + 4 * b * i));
  MESSAGE("Forchheimer bed: q " << flows[1] << " m/s (closed form " << q << ", Darcy " << flows[0] << "), drag "
                                << drags[1] << " N vs gamma_w i V " << seepage << " N");
  CHECK(drags[1] == doctest::Approx(seepage).epsilon(0.005).scale(0));
  CHECK(flows[1] < 0.9 * flows[0]);
  CHECK(flows[1] == doctest::Approx(q).epsilon(0.03).scale(0));
}

namespace {
/// Per-grain drag and the flux through the bed's bottom for conductivity k0, on a bed with a
/// loose pocket (the grains of one upper corner removed), so that the head field is not 1D.
template <class Closure>
std::vector<Vec<3>> drags_at(const dem::Particles<3>& p, double L, double H, double k0, double* flux = nullptr) {
  darcy::PatchId bottom = -1;
  auto flow = bed::column(L, H, 4, 5, 0.3 * H, nullptr, &bottom);
  typename DarcyCoupling<Cartesian<3>, Closure>::Settings cs;
  cs.law = {k0, 0.4};
  cs.porosity.periodic = {true, true, false};
  cs.warn = [](const std::string&) {};
  DarcyCoupling<Cartesian<3>, Closure> fluid(flow, cs);
  fluid.exchange(p, 0.0);
  if (flux) *flux = -flow.patch_outflow(bottom);
  std::vector<Vec<3>> f;
  for (std::size_t i = 0; i < p.size(); ++i) f.push_back(fluid.drag(p, i));
  return f;
}
}  // namespace

TEST_CASE("under_darcys_law_the_seepage_force_does_not_depend_on_k0_while_the_thesis_drag_grows_with_it") {
  // Eq. 5.1 with k(e) = k0 f(e)/f(e0): scaling k0 by c scales k in every cell by c, so the head
  // field solves the same equation, the flux scales by c and the Darcy-consistent force
  // gamma_w i V_p (which holds only the head) is unchanged: under this closure the grains cannot
  // feel k0 (Fig. 5.9(a)'s rise of the sand rate with k0 needs a drag on the water's speed).
  // Ergun's beta u_r (Eq. 5.3) grows with q: the viscous term by c, the inertial by c^2, so the
  // total by a factor in [c, c^2].
  const Setup s;
  dem::Particles<3> p;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const Vec<3>& x = s.p.position[i];
    if (x.x() < 0.5 * s.L && x.y() < 0.5 * s.L && x.z() > 0.5 * s.H) continue;  // the loose pocket
    p.add(x, bed::r, bed::rho_s);
  }
  const double c = 3.0;
  double q1 = 0, q3 = 0;
  const auto f1 = drags_at<DarcyConsistent>(p, s.L, s.H, 0.025, &q1);
  const auto f3 = drags_at<DarcyConsistent>(p, s.L, s.H, c * 0.025, &q3);
  double worst = 0, lateral = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    worst = std::max(worst, (f3[i] - f1[i]).norm() / f1[i].norm());
    lateral = std::max(lateral, std::hypot(f1[i].x(), f1[i].y()) / f1[i].norm());
  }
  double s1 = 0, s3 = 0;
  const auto g1 = drags_at<ErgunWenYu>(p, s.L, s.H, 0.025);
  const auto g3 = drags_at<ErgunWenYu>(p, s.L, s.H, c * 0.025);
  for (std::size_t i = 0; i < p.size(); ++i) s1 += g1[i].z(), s3 += g3[i].z();
  MESSAGE(p.size() << " grains, largest lateral share of a grain's force " << lateral << "; k0 x3: flux x" << q3 / q1
                   << ", seepage force per grain changes by at most " << worst << " (relative); Ergun's total drag x"
                   << s3 / s1);
  CHECK(lateral > 0.05);  // the pocket bends the flow: the invariance is not the 1D column's
  CHECK(q3 / q1 == doctest::Approx(c).epsilon(1e-8).scale(0));
  CHECK(worst < 1e-7);  // the steady solve's tolerance, 1e-10 relative residual
  CHECK(s3 / s1 > c);
  CHECK(s3 / s1 < c * c);
}
