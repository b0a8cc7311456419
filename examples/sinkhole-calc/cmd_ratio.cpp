// sinkhole-calc ratio: q_s/q_w = 0.18 ln(D/d_p) (Eq. 3.1 = 4.1), fitted for 3.1 <= D/d_p <= 53.6;
// below 3.1 the defect jams (ratio 0, jammed true).
#include <sinkhole/analytical/erosion_ratio.hpp>

#include <memory>

#include "command.hpp"

namespace {
void setup_ratio(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  namespace a = sinkhole::analytical;
  auto* D = &cmd.quantity<u::length>("--defect", "defect size D (slot width or orifice size)", "length", "",
                                     "D/d_p <= 53.6 unless --extrapolate");
  auto* dp = &cmd.quantity<u::length>("--dp", "mean grain diameter d_p", "length", "", "> 0");
  auto extrapolate = std::make_shared<bool>(false);
  cmd.app().add_flag("--extrapolate", *extrapolate, "use the fit beyond D/d_p = 53.6");
  cmd.run = [=](sinkhole::calc::Output& out) {
    sinkhole::require((*D)().value() > 0.0, "--defect must be > 0");
    sinkhole::require((*dp)().value() > 0.0, "--dp must be > 0");
    const auto r = [&] {
      try {
        return a::erosion_ratio((*D)(), (*dp)(), *extrapolate ? a::Extrapolation::allow : a::Extrapolation::forbid);
      } catch (const sinkhole::Error& e) {
        throw sinkhole::Error(std::string(e.what()) + " [--defect, --dp; pass --extrapolate to use the fit beyond]");
      }
    }();
    out.add("ratio", r.ratio, "1");
    out.add_bool("jammed", r.jammed);
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(ratio, "ratio",
                      "sand-to-water flow ratio q_s/q_w = 0.18 ln(D/d_p) (Eq. 3.1) and jamming below D/d_p = 3.1", setup_ratio);
