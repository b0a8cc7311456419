// sinkhole-calc stokes: Stokes-law sand and water discharge through a 2D opening (Ch. 7, E20–E21).
#include <sinkhole/analytical/inflow.hpp>
#include <sinkhole/analytical/stokes_discharge.hpp>

#include "command.hpp"

namespace {
void setup_stokes(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  namespace a = sinkhole::analytical;
  auto* dp = &cmd.quantity<u::length>("--dp", "grain diameter d_p", "length", "", "> 0");
  auto* D = &cmd.quantity<u::length>("--opening", "slot width D", "length", "", "> 0");
  double* n = &cmd.number("--porosity", "porosity n", std::nullopt, "(0, 1)");
  auto* rho_s = &cmd.quantity<u::density>("--density", "grain density rho_s", "density", "", "> 0");
  auto* k = &cmd.quantity<u::hydraulic_conductivity>("--k", "hydraulic conductivity k", "velocity", "", "> 0");
  auto* hs = &cmd.quantity<u::length>("--sand-height", "sand cover h_s above the opening (Eq. 7.13)", "length", "",
                                      ">= D/(2 pi)");
  auto* hw = &cmd.quantity<u::length>("--water-layer", "water layer h_w above the sand", "length", "", ">= 0");
  auto* s0 = &cmd.quantity<u::length>("--s0", "free-fall arch height s0 (from `arch`)", "length", "", ">= 0");
  auto* mu = &cmd.quantity<u::dynamic_viscosity>("--mu", "water viscosity", "viscosity", "1e-3 Pa s", "> 0");
  cmd.run = [=](sinkhole::calc::Output& out) {
    sinkhole::require((*dp)().value() > 0.0, "--dp must be > 0");
    sinkhole::require((*D)().value() > 0.0, "--opening must be > 0");
    sinkhole::require(*n > 0.0 && *n < 1.0, "--porosity must be in (0, 1)");
    sinkhole::require((*rho_s)().value() > 0.0, "--density must be > 0");
    sinkhole::require((*k)().value() > 0.0, "--k must be > 0");
    sinkhole::require((*hw)().value() >= 0.0, "--water-layer must be >= 0");
    sinkhole::require((*hs)().value() >= (*D)().value() / (2.0 * sinkhole::constants::pi),
                      "--sand-height must be >= --opening / (2 pi) (Eq. 7.13)");
    sinkhole::require((*s0)().value() >= 0.0, "--s0 must be >= 0");
    sinkhole::require((*mu)().value() > 0.0, "--mu must be > 0");
    const auto vf0 = a::opening_water_velocity((*k)(), *n, (*D)(), (*hs)(), (*hw)());  // Eq. 7.13
    a::StokesDischargeParams p;
    p.grain_diameter = (*dp)();
    p.opening_width = (*D)();
    p.porosity = *n;
    p.grain_density = (*rho_s)();
    p.viscosity = (*mu)();
    p.arch_height = (*s0)();
    const auto r = a::stokes_discharge(p, vf0);
    out.add("v_f0", r.water_velocity.value(), "m/s");
    out.add("t0_exact", r.t0_exact.value(), "s");
    out.add("t0_taylor", r.t0_taylor.value(), "s");
    out.add("v_s0", r.sand_velocity.value(), "m/s");
    out.add("q_f", r.water_flow.value(), "m^2/s");
    out.add("q_s", r.sand_flow.value(), "m^2/s");
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(stokes, "stokes",
                      "Stokes-law sand and water discharge per unit width of a 2D opening (Eqs. 7.1-7.16, E20-E21)",
                      setup_stokes);
