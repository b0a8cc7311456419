// Probes (scene/probes.hpp): measurement spheres (porosity, Love–Weber stress, grain velocity) and
// head probes, and their placement from a scene file's [[probe]] array.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <sinkhole/scene/probes.hpp>

#include "bed.hpp"

using namespace sinkhole;

TEST_CASE("measurement_sphere_porosity_of_a_cubic_lattice_is_one_minus_pi_over_6") {
  dem::Particles<3> p;
  const double a = 2 * bed::r;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) p.add(Vec<3>(i * a, j * a, k * a), bed::r, bed::rho_s);
  scene::Probes<3> probes;
  probes.add(scene::MeasurementSphere<3>{"m", Vec<3>(10.3 * a, 9.8 * a, 10.1 * a), 6 * a});
  auto sys = dem::System<3>();
  for (std::size_t i = 0; i < p.size(); ++i) sys.add_grain(p.position[i], bed::r, bed::rho_s);
  probes.measure(sys);
  const double n = probes.readings()[0].porosity, expected = 1 - constants::pi / 6;
  MESSAGE("measurement sphere of 6 a in a cubic lattice: n = " << n << " vs " << expected);
  CHECK(std::abs(n - expected) < 0.01);
  CHECK(probes.readings()[0].grains > 800);
}

TEST_CASE("measurement_sphere_stress_of_one_pressed_pair_is_kn_overlap_times_branch_over_volume") {
  auto law = dem::table_5_1_law<3>();
  dem::System<3> sys(law, law);
  const double delta = 1e-6, l = 2 * bed::r - delta;
  sys.add_grain(Vec<3>(0, 0, 0), bed::r, bed::rho_s, Vec<3>(0.1, 0, 0));
  sys.add_grain(Vec<3>(0, 0, l), bed::r, bed::rho_s, Vec<3>(0.3, 0, 0));
  sys.rebuild();
  scene::Probes<3> probes;
  const double R = 2e-3;
  probes.add(scene::MeasurementSphere<3>{"pair", Vec<3>(0, 0, 0.5 * l), R});
  probes.add(scene::MeasurementSphere<3>{"away", Vec<3>(0.01, 0, 0), R});
  probes.measure(sys);
  const auto& s = probes.readings()[0];
  const double V = 4.0 / 3.0 * constants::pi * R * R * R;
  CHECK(s.contacts == 1);
  CHECK(s.stress(2, 2) == doctest::Approx(law.normal.kn * delta * l / V).epsilon(1e-9).scale(0));  // compression > 0
  CHECK(std::abs(s.stress(0, 0)) < 1e-12 * s.stress(2, 2));
  CHECK(std::abs(s.stress(0, 2)) < 1e-12 * s.stress(2, 2));
  CHECK(s.velocity.x() == doctest::Approx(0.2).epsilon(1e-12).scale(0));  // equal volumes
  CHECK(probes.readings()[1].contacts == 0);
  CHECK(probes.readings()[1].porosity == 1.0);
  CHECK(probes.header().size() == probes.values().size());
  CHECK(probes.header()[0] == "pair_porosity");
}

TEST_CASE("head_probe_reads_the_cell_head_and_nan_outside_the_grid") {
  darcy::PatchId top = -1;
  auto flow = bed::column(0.01, 0.02, 2, 10, 0.05, &top);
  flow.solve_steady({});
  scene::Probes<3> probes;
  probes.add(scene::HeadProbe<3>{"mid", Vec<3>(0.005, 0.005, 0.0101)});
  probes.add(scene::HeadProbe<3>{"out", Vec<3>(0.005, 0.005, 0.03)});
  probes.measure_heads(flow);
  // linear head 0.05 (1 - z/H): the cell centred at z = 11 mm
  CHECK(probes.head_values()[0] == doctest::Approx(0.05 * (1 - 0.011 / 0.02)).epsilon(1e-8).scale(0));
  CHECK(std::isnan(probes.head_values()[1]));
}

TEST_CASE("probes_are_placed_from_the_scene_file_with_one_line_errors") {
  const std::string good = R"(
[[probe]]
kind = "sphere"
name = "above"
centre = ["5 mm", "12.5 mm", "15 mm"]
radius = "3 mm"
[[probe]]
kind = "head"
name = "h1"
point = ["1 cm", "12.5 mm", "7.5 mm"]
)";
  std::istringstream in(good);
  const auto probes = scene::parse_probes<3>(toml::parse(in, "scene.toml"), "scene.toml");
  REQUIRE(probes.spheres().size() == 1);
  REQUIRE(probes.heads().size() == 1);
  CHECK(probes.spheres()[0].radius == doctest::Approx(3e-3).scale(0));
  CHECK(probes.heads()[0].point.x() == doctest::Approx(0.01).scale(0));
  auto error_of = [](const std::string& text) -> std::string {
    std::istringstream s(text);
    try {
      scene::parse_probes<3>(toml::parse(s, "bad.toml"), "bad.toml");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  const std::string bad_unit = error_of("[[probe]]\nkind = \"sphere\"\nname = \"a\"\ncentre = [\"1 mm\", \"1 mm\", \"1 mm\"]\nradius = \"3 s\"\n");
  CHECK(bad_unit.find("bad.toml:5") != std::string::npos);
  CHECK(bad_unit.find("probe.radius") != std::string::npos);
  const std::string unknown = error_of("[[probe]]\nkind = \"head\"\nname = \"a\"\npoint = [\"1 mm\", \"1 mm\", \"1 mm\"]\nradius = \"3 mm\"\n");
  CHECK(unknown.find("unknown key 'probe.radius'") != std::string::npos);
  CHECK(error_of("[[probe]]\nkind = \"cube\"\nname = \"a\"\n").find("not one of") != std::string::npos);
  CHECK(error_of("[[probe]]\nkind = \"head\"\nname = \"a\"\npoint = [\"1 mm\", \"1 mm\"]\n").find("expected 3 lengths") !=
        std::string::npos);
  CHECK(error_of("[[probe]]\nkind = \"sphere\"\nname = \"a\"\ncentre = [\"1 mm\", \"1 mm\", \"1 mm\"]\n").find("missing key 'probe.radius'") !=
        std::string::npos);
}
