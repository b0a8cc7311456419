// sinkhole-calc beverloo: Beverloo's dry discharge (Eq. 2.17 = 5.8): 2D slot (exponent 1.5, per
// unit width) or 3D orifice (2.5); mass, bulk-volume and solid-volume rates (ERRATA E14).
#include <sinkhole/analytical/beverloo.hpp>

#include <cmath>
#include <memory>

#include "command.hpp"

namespace {
void setup_beverloo(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  namespace a = sinkhole::analytical;
  auto dim = std::make_shared<int>(3);
  cmd.app().add_option("--dim", *dim, "2 (slot, rates per unit width) or 3 (orifice)")->required()->check(CLI::IsMember({2, 3}));
  auto* W0 = &cmd.quantity<u::length>("--opening", "opening W0 (slot width or orifice diameter)", "length", "", "> k d_p");
  auto* dp = &cmd.quantity<u::length>("--dp", "grain diameter d_p", "length", "", "> 0");
  auto* rho = &cmd.quantity<u::density>("--density", "grain density rho_s (bulk = rho_s (1 - n))", "mass/volume", "", "> 0");
  double* n = &cmd.number("--porosity", "porosity n", std::nullopt, "(0, 1)");
  double* C = &cmd.number("--C", "Beverloo constant C", 0.58, "> 0");
  double* k = &cmd.number("--k-shape", "Beverloo edge constant k", 1.5, ">= 0");
  cmd.run = [=](sinkhole::calc::Output& out) {
    sinkhole::require(*n > 0.0 && *n < 1.0, "--porosity must be in (0, 1)");
    sinkhole::require((*dp)().value() > 0.0, "--dp must be > 0");
    sinkhole::require((*rho)().value() > 0.0, "--density must be > 0");
    sinkhole::require(*C > 0.0, "--C must be > 0");
    sinkhole::require(*k >= 0.0, "--k-shape must be >= 0");
    sinkhole::require((*W0)().value() > *k * (*dp)().value(), "--opening must be > k d_p (--k-shape times --dp)");
    const a::BeverlooConstants c{*C, *k};
    auto finite = [](double v) {
      sinkhole::require(std::isfinite(v), "--opening, --density and --C give a non-finite rate");
      return v;
    };
    if (*dim == 2) {
      const auto r = a::beverloo_slot((*W0)(), (*dp)(), (*rho)(), *n, c);
      out.add("mass_rate", finite(r.mass_rate.value()), "kg/(s m)");
      out.add("bulk_volume_rate", finite(r.bulk_volume_rate.value()), "m^2/s");
      out.add("solid_volume_rate", finite(r.solid_volume_rate.value()), "m^2/s");
    } else {
      const auto r = a::beverloo_orifice((*W0)(), (*dp)(), (*rho)(), *n, c);
      out.add("mass_rate", finite(r.mass_rate.value()), "kg/s");
      out.add("bulk_volume_rate", finite(r.bulk_volume_rate.value()), "m^3/s");
      out.add("solid_volume_rate", finite(r.solid_volume_rate.value()), "m^3/s");
    }
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(beverloo, "beverloo",
                      "Beverloo dry discharge through a 2D slot (per unit width) or a 3D orifice (Eq. 2.17 = 5.8)", setup_beverloo);
