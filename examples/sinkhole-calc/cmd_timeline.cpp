// sinkhole-calc timeline: erosion-void growth and water drawdown above a crown defect.
//   --dim 2: Ch. 3 slot (Eq. 3.3, 3.1, 3.5-3.10), heights from the pipe centre (--water-level);
//   --dim 3: Ch. 4 orifice (Eq. 4.6, 4.1, 4.7-4.12 with the full / truncated cone of ERRATA E5, E6),
//            sand height from the pipe centre, --water-layer above the sand.
// Prints a short table of the series and the summary; --csv FILE writes every step.
#include <sinkhole/analytical/erosion_void.hpp>
#include <sinkhole/analytical/permeability.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"

namespace {
namespace u = sinkhole::units;
namespace a = sinkhole::analytical;

struct Row { double t, h_void, apex, surface, q_w, q_s, eroded; };

template <class Timeline>
std::vector<Row> rows_of(const Timeline& tl) {
  std::vector<Row> rows;
  rows.reserve(tl.series.size());
  for (const auto& s : tl.series)
    rows.push_back({s.time.value(), s.void_height.value(), s.sand_height_above_pipe_centre.value(),
                    s.water_surface_above_pipe_centre.value(), s.water_rate.value(), s.sand_rate.value(),
                    s.eroded_solid.value()});
  return rows;
}

void write_csv(const std::string& path, const std::vector<Row>& rows, int dim) {
  std::ofstream f(path);
  sinkhole::require(static_cast<bool>(f), "--csv: cannot open '" + path + "' for writing");
  const char* rate = dim == 2 ? "m2_s" : "m3_s";
  f << "time_s,void_height_m,sand_apex_above_pipe_centre_m,water_surface_above_pipe_centre_m,water_rate_" << rate
    << ",sand_rate_" << rate << ",eroded_solid_" << (dim == 2 ? "m2" : "m3") << '\n';
  char buf[256];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", r.t, r.h_void, r.apex, r.surface, r.q_w,
                  r.q_s, r.eroded);
    f << buf;
  }
  sinkhole::require(static_cast<bool>(f), "--csv: writing '" + path + "' failed");
}

void print_series(const std::vector<Row>& rows, int dim) {
  const char* unit = dim == 2 ? "ml/(s m)" : "ml/s";
  std::printf("  %9s %9s %9s %11s %12s %12s\n", "t [s]", "h_void", "apex", "water", dim == 2 ? "q_w" : "Q_w",
              dim == 2 ? "q_s" : "Q_s");
  std::printf("  %9s %9s %9s %11s %12s %12s\n", "", "[mm]", "[mm]", "[mm]", unit, unit);
  const std::size_t n = rows.size(), shown = 10;
  std::size_t last = static_cast<std::size_t>(-1);
  for (std::size_t j = 0; j <= shown; ++j) {
    const std::size_t i = n <= 1 ? 0 : (j * (n - 1) + shown / 2) / shown;
    if (i == last) continue;
    last = i;
    const auto& r = rows[i];
    std::printf("  %9.2f %9.1f %9.1f %11.1f %12.4g %12.4g\n", r.t, r.h_void * 1e3, r.apex * 1e3, r.surface * 1e3,
                r.q_w * 1e6, r.q_s * 1e6);
  }
  std::printf("  (heights from the pipe centre; %zu steps)\n", n > 0 ? n - 1 : 0);
}

void setup_timeline(sinkhole::calc::Subcommand& cmd) {
  auto dim = std::make_shared<int>(3);
  cmd.app().add_option("--dim", *dim, "2 (slot, Ch. 3) or 3 (orifice, Ch. 4)")->required()->check(CLI::IsMember({2, 3}));
  auto* dp = &cmd.quantity<u::length>("--dp", "mean grain diameter d_p", "length", "", "> 0");
  auto* D = &cmd.quantity<u::length>("--defect", "defect size D (slot width or orifice side)", "length", "", "3.1 <= D/d_p <= 53.6 for erosion");
  auto* rp = &cmd.quantity<u::length>("--pipe-radius", "pipe radius", "length", "", "> 0");
  auto* hs = &cmd.quantity<u::length>("--sand-height", "sand surface above the pipe centre h_s", "length", "", "> pipe radius + r_eq");
  double* n = &cmd.number("--porosity", "porosity n", std::nullopt, "(0, 1)");
  auto* phi = &cmd.quantity<u::angle>("--repose-angle", "repose angle phi of the void's slope", "angle", "", "(0, 90) deg");
  auto* L = &cmd.quantity<u::length>("--box-length", "box length L (drawdown area)", "length", "", "> 0");
  auto* W = &cmd.quantity<u::length>("--box-width", "box width W (--dim 3)", "length", "required with --dim 3", "> 0");
  auto* hw = &cmd.quantity<u::length>("--water-level", "water surface above the pipe centre (--dim 2, Ch. 3)", "length",
                                      "required with --dim 2", "> --sand-height");
  auto* layer = &cmd.quantity<u::length>("--water-layer", "free water above the sand surface (--dim 3, Ch. 4)", "length",
                                         "required with --dim 3", "> 0");
  auto* k = &cmd.quantity<u::hydraulic_conductivity>("--k", "permeability k", "velocity",
                                                     "Kozeny-Carman (Eq. 7.14, rho_f g)", "> 0");
  auto* dt = &cmd.quantity<u::time>("--dt", "time step", "time", "auto (about 400 steps)", "> 0");
  auto shape = std::make_shared<std::string>("cone");
  cmd.app()
      .add_option("--shape", *shape, "void shape: cone (ERRATA E5) or truncated (over the pipe, E6)")
      ->check(CLI::IsMember({"cone", "truncated"}))
      ->default_str("cone");
  auto csv = std::make_shared<std::string>();
  cmd.app().add_option("--csv", *csv, "write the whole series to this CSV file");

  cmd.run = [=, &cmd](sinkhole::calc::Output& out) {
    using sinkhole::require;
    require(*n > 0.0 && *n < 1.0, "--porosity must be in (0, 1)");
    require((*dp)().value() > 0.0, "--dp must be > 0");
    require((*D)().value() > 0.0, "--defect must be > 0");
    require((*rp)().value() > 0.0, "--pipe-radius must be > 0");
    require((*hs)() > (*rp)(), "--sand-height must be > --pipe-radius (both from the pipe centre)");
    require((*L)().value() > 0.0, "--box-length must be > 0");
    const double phi_rad = (*phi)().value();
    require(phi_rad > 0.0 && phi_rad < 3.14159265358979323846 / 2.0, "--repose-angle must be in (0, 90) deg");
    const auto conductivity = k->given() ? (*k)() : a::kozeny_carman((*dp)(), *n);
    require(conductivity.value() > 0.0, "--k must be > 0");
    const auto step = dt->given() ? (*dt)() : u::time::from_value(0.0);
    require(!dt->given() || step.value() > 0.0, "--dt must be > 0");
    const auto void_shape = *shape == "truncated" ? a::VoidShape::truncated : a::VoidShape::cone;
    auto with_flags = [](auto&& f) {
      try {
        return f();
      } catch (const sinkhole::Error& e) {
        throw sinkhole::Error(std::string(e.what()) + " [--defect, --dp, --sand-height, --pipe-radius, --dt]");
      }
    };

    std::vector<Row> rows;
    double t_reach = 0.0, ratio = 0.0;
    bool jammed = false, exceeds = false;
    std::string reason;
    if (*dim == 2) {
      require(hw->given(), "--water-level is required with --dim 2 (water surface above the pipe centre)");
      require(!layer->given(), "--water-layer is for --dim 3; with --dim 2 give --water-level (from the pipe centre)");
      require((*hw)() > (*hs)(), "--water-level must be > --sand-height (both from the pipe centre)");
      const auto tl = with_flags([&] {
        return a::erosion_timeline_2d({(*dp)(), (*D)(), (*rp)(), (*hs)(), (*hw)(), *n, (*phi)(), (*L)(), conductivity,
                                       void_shape, a::SlotInflowForm::small_opening, step});
      });
      rows = rows_of(tl);
      t_reach = tl.t_reach.value(), ratio = tl.ratio, jammed = tl.jammed, exceeds = tl.exceeds_box;
      reason = a::to_string(tl.stop_reason);
    } else {
      require(layer->given(), "--water-layer is required with --dim 3 (free water above the sand)");
      require(!hw->given(), "--water-level is for --dim 2; with --dim 3 give --water-layer (above the sand)");
      require(W->given(), "--box-width is required with --dim 3");
      require((*W)().value() > 0.0, "--box-width must be > 0");
      require((*layer)().value() > 0.0, "--water-layer must be > 0");
      const auto tl = with_flags([&] {
        return a::erosion_timeline_3d({(*dp)(), (*D)(), (*rp)(), (*hs)(), (*layer)(), *n, (*phi)(), (*L)(), (*W)(),
                                       conductivity, void_shape, step});
      });
      rows = rows_of(tl);
      t_reach = tl.t_reach.value(), ratio = tl.ratio, jammed = tl.jammed, exceeds = tl.exceeds_box;
      reason = a::to_string(tl.stop_reason);
    }
    if (!csv->empty()) write_csv(*csv, rows, *dim);
    const bool json = cmd.app().get_parent()->get_option("--json")->count() > 0;
    if (!json) print_series(rows, *dim);
    out.add("t_reach", t_reach, "s");
    out.add_text("stop_reason", reason);
    out.add("k", conductivity.value(), "m/s");
    out.add("ratio", ratio, "1");
    out.add_bool("jammed", jammed);
    out.add("void_height", rows.back().h_void, "m");
    out.add("water_drop", rows.front().surface - rows.back().surface, "m");
    out.add_bool("exceeds_box", exceeds);
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(timeline, "timeline",
                      "erosion-void growth and water drawdown until the void reaches the defect or the water drains "
                      "(Ch. 3 Eq. 3.5-3.10 in 2D, Ch. 4 Eq. 4.7-4.12 in 3D)",
                      setup_timeline);
