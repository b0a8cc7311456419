#pragma once
// The jet-column scene of the coupling tests: a bed of 1.5 mm grains on a permeable floor in a
// column with periodic sides (no wall friction), upward Darcy flow from a bottom inlet whose head
// rises linearly in time (DESIGN section 6, Ch. 8's fluidisation question). The bed lifts when the
// seepage force on it reaches its submerged weight: Terzaghi's critical gradient
//   i_c = (G_s - 1)(1 - n),  i.e. a head drop across the bed  dh_c = (G_s - 1) V_s / A across the bed,
// independent of how the bed height H_b (and so n = 1 - V_s / (A H_b)) is defined.
// The lift is found by bisection on a held head: from the same settled bed (a copy of the
// System), the inlet head drop dh is held for `hold` seconds; the bed has lifted when the grains'
// mean height rose by more than `lift_fraction` d_p (the elastic unloading of the contacts is
// ~1e-3 d_p at these stiffnesses; above dh_c the bed accelerates at ~(dh/dh_c - 1) g (1 - 1/G_s)).
// A held head has no ramp lag; the bracket [dh_below, dh_above] narrows to `tolerance` dh_c.
#include <algorithm>
#include <cmath>
#include <vector>

#include "bed.hpp"

namespace jet {
using namespace sinkhole;

struct Params {
  int m = 4;                   // BCC unit cells across (periodic), spacing bed::a
  int layers = 8;              // BCC unit cells up
  double stiffness = 1e3;      // N/m, kn = ks (the critical gradient is a force balance)
  double settle = 0.25;        // s of settling (buoyancy, no flow; damping 0.7) before the trials
  double hold = 0.1;           // s, each trial's held head
  double lo = 0.8, hi = 1.6;   // initial bracket of the inlet head drop, x dh_c
  double tolerance = 0.01;     // bracket width to stop at, x dh_c
  double interval = 0.005;     // s, coupling interval
  double lift_fraction = 0.1;  // lift = mean height rise of this x d_p during the hold
  int cells_across = 2;
  double cell_height = bed::a; // m, Darcy cell height (one BCC unit cell; a face at z = 0)
};

struct Trial {
  double dh = 0, rise = 0, drag_over_weight = 0;
};

struct Result {
  std::size_t grains = 0;
  double solid_volume = 0, area = 0, bed_height = 0, porosity = 0;
  double Gs = 0, i_c = 0, dh_c = 0;  // dh_c: the bed's critical drop (the inlet's is larger: fixed layer)
  double dh_below = 0, dh_above = 0;  // bracket of the inlet head drop: no lift / lift
  double i_below = 0, i_above = 0;    // the bed's gradient (from the drag at rest) at those heads
  double i_lift = 0;                  // bracket middle
  std::vector<Trial> trials;
};

template <class Closure = coupling::DarcyConsistent>
Result run(const Params& P) {
  Result R;
  const double L = P.m * bed::a;
  auto law = dem::table_5_1_law<3>();
  law.normal.kn = P.stiffness;
  law.tangential.ks = P.stiffness;
  // the lattice rests on one BCC unit cell of fixed grains (z in [-a, 0)), so that the bottom Darcy
  // cell has the bed's porosity (a plane floor would leave a looser first layer, whose smaller
  // seepage force per grain lets the bed above it lift early)
  const double Hbox = P.layers * bed::a * 2.0, a = bed::a;
  dem::SystemSettings ss;
  ss.threads = 1;
  ss.local_damping = 0.7;  // settling
  dem::System<3> sys(law, law, dem::Domain<3>::box({0, 0, -a}, {L, L, Hbox}, {true, true, false}), ss);
  sys.add_wall(dem::Wall<3>::plane({0, 0, -a}, {0, 0, 1}));
  bed::bcc(P.m, P.layers + 1, [&](const Vec<3>& x) { sys.add_grain(x - Vec<3>(0, 0, a), bed::r, bed::rho_s); });
  for (std::size_t i = 0; i < sys.size(); ++i)
    if (sys.particles().position[i].z() < 0) sys.particles().fix(i);
  sys.structure_changed();
  sys.set_time_step(sys.auto_time_step());
  for (std::size_t i = 0; i < sys.size(); ++i)
    if (sys.particles().inv_mass[i] > 0) {
      ++R.grains;
      R.solid_volume += dem::sphere_volume(sys.particles().radius[i]);
    }
  R.area = L * L;

  // Darcy column: [0, L]^2 x [0, Hcol], inlet at the bottom, free water surface at the top.
  const int cz = static_cast<int>(std::ceil((P.layers + 1) * a / P.cell_height)) + 1;
  const double Hcol = cz * P.cell_height - a;  // column top (the grid spans [-a, Hcol])
  const double rho_w = darcy::WaterProperties{}.density;
  R.Gs = bed::rho_s / rho_w;
  R.dh_c = (R.Gs - 1.0) * R.solid_volume / R.area;
  dem::Gravity<3> gravity;

  // one coupled run of `duration` at a held head drop dh from the state `s`
  // (drag_z: the drag on the grains at the start, the bed still at rest)
  auto coupled = [&](dem::System<3>& s, double dh, double duration, double* drag_z) {
    darcy::PatchId top = -1, bottom = -1;
    auto flow = bed::column(L, Hcol + a, P.cells_across, cz, Hcol + dh, &top, &bottom, -a);
    flow.boundary().set_level(top, Hcol);  // datum z = 0: the free surface at the column top
    typename coupling::DarcyCoupling<Cartesian<3>, Closure>::Settings cs;
    cs.interval = P.interval;
    cs.law = {0.025, 0.4};
    cs.porosity.periodic = {true, true, false};
    cs.top_patch = top;
    cs.warn = [](const std::string&) {};
    coupling::DarcyCoupling<Cartesian<3>, Closure> fluid(flow, cs);
    fluid.exchange(s.particles(), s.time());
    if (drag_z) *drag_z = fluid.last_exchange().total_drag.z();
    coupling::advance(s, fluid, duration, gravity);
  };
  auto mean_height = [](const dem::System<3>& s) {
    double z = 0;
    double n = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.particles().inv_mass[i] > 0) z += s.particles().position[i].z(), n += 1;
    return z / n;
  };

  coupled(sys, 0.0, P.settle, nullptr);
  ss.local_damping = 0.1;  // Table 5.1 from here on
  sys.set_settings(ss);
  double top_z = 0;
  for (const auto& x : sys.particles().position) top_z = std::max(top_z, x.z());
  R.bed_height = top_z + bed::r;
  R.porosity = 1.0 - R.solid_volume / (R.area * R.bed_height);
  R.i_c = (R.Gs - 1.0) * (1.0 - R.porosity);

  const double z0 = mean_height(sys), weight = (bed::rho_s - rho_w) * constants::gravity * R.solid_volume;
  auto lifts = [&](double f) {
    dem::System<3> s = sys;
    Trial t;
    t.dh = f * R.dh_c;
    double fz = 0;
    coupled(s, t.dh, P.hold, &fz);
    t.rise = mean_height(s) - z0;
    t.drag_over_weight = fz / weight;
    R.trials.push_back(t);
    return t.rise > P.lift_fraction * 2 * bed::r;
  };
  double lo = P.lo, hi = P.hi;
  if (lifts(lo) || !lifts(hi)) return R;  // no bracket: i_above = 0
  while (hi - lo > P.tolerance) {
    const double mid = 0.5 * (lo + hi);
    (lifts(mid) ? hi : lo) = mid;
  }
  // the bed's gradient i = F_drag / (gamma_w A H_b) at the bracketing heads (the Darcy-consistent
  // drag is the seepage force gamma_w i V), so i / i_c = F_drag / W'
  for (const auto& t : R.trials) {
    if (t.dh == lo * R.dh_c) R.i_below = t.drag_over_weight * R.i_c;
    if (t.dh == hi * R.dh_c) R.i_above = t.drag_over_weight * R.i_c;
  }
  R.dh_below = lo * R.dh_c;
  R.dh_above = hi * R.dh_c;
  R.i_lift = 0.5 * (R.i_below + R.i_above);
  return R;
}
}  // namespace jet
