// sinkhole-calc arch: the free-fall arch above a 2D opening and its dry discharge (Ch. 6, E16–E19).
#include <sinkhole/analytical/free_fall_arch.hpp>

#include "command.hpp"

namespace {
void setup_arch(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  namespace a = sinkhole::analytical;
  auto* dp = &cmd.quantity<u::length>("--dp", "grain diameter d_p", "length", "", "> 0");
  auto* D = &cmd.quantity<u::length>("--opening", "slot width D (D0 = D - 1.5 d_p)", "length", "", "> 0");
  double* n = &cmd.number("--porosity", "porosity at the opening", std::nullopt, "[0, 1)");
  auto* phi = &cmd.quantity<u::angle>("--friction-angle", "inter-particle friction angle phi_p", "angle", "", "(0, 90) deg");
  auto* g = &cmd.quantity<u::acceleration>("--g", "gravitational acceleration", "acceleration", "9.81 m/s^2", "> 0");
  cmd.run = [=](sinkhole::calc::Output& out) {
    sinkhole::require((*dp)().value() > 0.0, "--dp must be > 0");
    sinkhole::require((*D)().value() > 0.0, "--opening must be > 0");
    sinkhole::require(*n >= 0.0 && *n < 1.0, "--porosity must be in [0, 1)");
    const double phi_rad = (*phi)().value();
    sinkhole::require(phi_rad > 0.0 && phi_rad < 0.5 * sinkhole::constants::pi, "--friction-angle must be in (0, 90) deg");
    sinkhole::require((*g)().value() > 0.0, "--g must be > 0");
    a::FreeFallArchParams p;
    p.grain_diameter = (*dp)();
    p.opening_width = (*D)();
    p.porosity = *n;
    p.friction_angle = (*phi)();
    p.gravity = (*g)();
    const auto r = a::free_fall_arch(p);
    const double deg = 180.0 / sinkhole::constants::pi;
    out.add_bool("arch", r.arch);
    out.add("theta_deg", r.theta.value() * deg, "deg");
    out.add("dtheta_deg", r.dtheta.value() * deg, "deg");
    out.add("M", r.M, "1");
    out.add("m", r.m, "1");
    out.add_bool("parity_consistent", r.parity_consistent);
    out.add("R", r.R.value(), "m");
    out.add("s0", r.s0.value(), "m");
    out.add("q_integral", r.q_integral.value(), "m^2/s");
    out.add("q_approx", r.q_approx.value(), "m^2/s");
    if (!r.arch) out.add_text("reason", r.reason);
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(arch, "arch",
                      "free-fall arch above a 2D slot and the dry discharge per unit width (Eqs. 6.12-6.25, E16-E19)",
                      setup_arch);
