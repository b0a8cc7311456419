// sinkhole-calc velocity: Nedderman–Tüzün kinematic sand velocity above a defect (Eq. 4.4, ERRATA E9).
#include <sinkhole/analytical/kinematic_velocity.hpp>

#include "command.hpp"

namespace {
void setup_velocity(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  namespace a = sinkhole::analytical;
  auto geometry = std::make_shared<std::string>("plane");
  cmd.app()
      .add_option("--geometry", *geometry, "plane (slot, Eq. 4.4) or axisymmetric (orifice, Bessel series)")
      ->check(CLI::IsMember({"plane", "axisymmetric"}))
      ->default_str("plane");
  auto* dp = &cmd.quantity<u::length>("--dp", "grain diameter d_p (sets the default B)", "length", "", "> 0");
  auto* D = &cmd.quantity<u::length>("--defect", "slot width or orifice diameter D", "length", "", "> 0");
  auto* W = &cmd.quantity<u::length>("--bin-width", "bin width (plane) or diameter (axisymmetric) W", "length", "", "> D");
  auto* vp = &cmd.quantity<u::velocity>("--far-velocity", "far-field mean sand velocity V_p (E9)", "velocity", "", ">= 0");
  auto* x = &cmd.quantity<u::length>("--x", "horizontal offset from the centreline", "length", "", "|x| <= W/2");
  auto* y = &cmd.quantity<u::length>("--y", "height above the defect", "length", "", ">= 0");
  auto* B = &cmd.quantity<u::length>("--B", "kinematic constant B (default 2.3 d_p plane, 2.8 d_p axisymmetric)",
                                     "length", "auto", "> 0");
  double* tol = &cmd.number("--tol", "series tolerance, bound on |v - v_N| / V_p", 1e-9, "(0, 1)");
  cmd.run = [=](sinkhole::calc::Output& out) {
    const auto g = *geometry == "axisymmetric" ? a::BinGeometry::axisymmetric : a::BinGeometry::plane;
    sinkhole::require((*dp)().value() > 0.0, "--dp must be > 0");
    sinkhole::require((*D)().value() > 0.0, "--defect must be > 0");
    sinkhole::require((*W)().value() > (*D)().value(), "--bin-width must be > --defect");
    sinkhole::require(*tol > 0.0 && *tol < 1.0, "--tol must be in (0, 1)");
    sinkhole::require((*vp)().value() >= 0.0, "--far-velocity must be >= 0");
    sinkhole::require((*y)().value() >= 0.0, "--y must be >= 0");
    sinkhole::require(std::abs((*x)().value()) <= 0.5 * (*W)().value(), "--x must satisfy |x| <= W/2 (inside the bin)");
    u::length b = a::default_kinematic_constant(g, (*dp)());
    if (B->given()) {
      b = (*B)();
      sinkhole::require(b.value() > 0.0, "--B must be > 0");
    }
    const auto r = a::kinematic_velocity({g, (*D)(), (*W)(), (*vp)(), b}, (*x)(), (*y)(), *tol);
    out.add("v", r.v.value(), "m/s");
    out.add("terms", r.terms, "1");
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(velocity, "velocity",
                      "Nedderman-Tuzun kinematic sand velocity above a slot or orifice (Eq. 4.4, E9)", setup_velocity);
