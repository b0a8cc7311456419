// sinkhole-calc reynolds: pore length and pore Reynolds number (Sec. 5.3), Darcy validity Re < 10.
#include <sinkhole/analytical/dimensionless.hpp>

#include <cmath>

#include "command.hpp"

namespace {
void setup_reynolds(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  namespace a = sinkhole::analytical;
  auto* v = &cmd.quantity<u::velocity>("--velocity", "pore water velocity |u_f|", "velocity", "", "any");
  auto* dp = &cmd.quantity<u::length>("--dp", "grain diameter d_p", "length", "", "> 0");
  double* n = &cmd.number("--porosity", "porosity n", std::nullopt, "(0, 1)");
  cmd.run = [=](sinkhole::calc::Output& out) {
    sinkhole::require(*n > 0.0 && *n < 1.0, "--porosity must be in (0, 1)");
    sinkhole::require((*dp)().value() > 0.0, "--dp must be > 0");
    const double re = a::pore_reynolds_number((*v)(), (*dp)(), *n);
    sinkhole::require(std::isfinite(re), "--velocity and --dp give a non-finite Reynolds number");
    out.add("l_pore", a::pore_length((*dp)(), *n).value(), "m");
    out.add("re", re, "1");
    out.add_bool("darcy_valid", a::darcy_valid(re));
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(reynolds, "reynolds",
                      "pore length L_pore and pore Reynolds number (Sec. 5.3); Darcy is valid for Re < 10", setup_reynolds);
