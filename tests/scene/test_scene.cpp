// Scene<Dim, Coord, Effects...>: effects named at compile time; exact save / restore.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <sinkhole/scene.hpp>

using namespace sinkhole;
using scene::Config;

namespace {

using Dry2 = scene::Scene<2, Cartesian<2>, scene::Gravity, scene::Walls>;
using Wet2 = scene::Scene<2, Cartesian<2>, scene::Gravity, scene::Walls, scene::DarcyFlow<>, scene::Buoyancy,
                          scene::Supply, scene::WaterLevel>;

// A small 2D bed (about 100 disks) over a floor slot, under water, softened contacts.
const char* small_scene = R"(
name = "test-small"
dimension = 2
effects = ["gravity", "walls", "darcy", "buoyancy", "supply", "water-level"]
[box]
width = "20 mm"
height = "40 mm"
[bed]
height = "14 mm"
diameter = "2 mm"
porosity = 0.2
settle_steps = 4000
[contact]
normal_stiffness = "1e5 N/m"
shear_stiffness = "1e5 N/m"
[defect]
kind = "floor"
size = "8 mm"
[water]
depth = "10 mm"
[run]
duration = "0.05 s"
)";

Config config(const std::string& text, const std::string& effects = "") {
  std::string t = text;
  if (!effects.empty()) {
    const auto a = t.find("effects = ");
    const auto b = t.find('\n', a);
    t.replace(a, b - a, "effects = " + effects);
  }
  return scene::load_scene_config(t, "test.toml");
}

}  // namespace

TEST_CASE("a dry scene type holds no Darcy state") {
  static_assert(!Dry2::has_darcy);
  static_assert(std::is_void_v<Dry2::DarcyEffect>);
  static_assert(Wet2::has_darcy && Wet2::has<scene::Supply>);
  // The dry scene's effect states are empty structs: the scene is the System plus the config.
  static_assert(std::is_empty_v<scene::Gravity::State<2, Cartesian<2>>> == false);  // holds g
  static_assert(sizeof(std::tuple_element_t<0, Dry2::States>) == sizeof(dem::Gravity<2>));
  static_assert(sizeof(Dry2::States) <= sizeof(dem::Gravity<2>) + sizeof(std::size_t) + 8);
  static_assert(sizeof(Dry2) < sizeof(Wet2));
  CHECK(sizeof(Dry2::States) < 64);
}

TEST_CASE("contact_edge_correction_is_on_by_default_and_the_scene_key_turns_it_off") {
  const Dry2 on(config(small_scene, "[\"gravity\", \"walls\"]"));
  CHECK(on.system().law().normal.edge_correction);
  std::string text = small_scene;
  text.replace(text.find("[contact]\n"), 10, "[contact]\nedge_correction = false\n");
  const Dry2 off(config(text, "[\"gravity\", \"walls\"]"));
  CHECK_FALSE(off.system().law().normal.edge_correction);
  CHECK_FALSE(off.system().wall_law().normal.edge_correction);
}

TEST_CASE("contact_wall_friction_sets_the_grain_wall_contacts_apart_and_defaults_to_the_grains") {
  auto with = [](const std::string& lines) {
    std::string text = small_scene;
    text.replace(text.find("[contact]\n"), 10, "[contact]\n" + lines);
    return text;
  };
  const Dry2 same(config(small_scene, "[\"gravity\", \"walls\"]"));
  CHECK(same.system().wall_law().tangential.mu == 0.5);
  const Dry2 follows(config(with("friction = 0.3\n"), "[\"gravity\", \"walls\"]"));
  CHECK(follows.system().wall_law().tangential.mu == 0.3);
  // Set apart, it survives the packing, which softens and re-stiffens both laws.
  const Dry2 apart(config(with("wall_friction = 0.0\n"), "[\"gravity\", \"walls\"]"));
  CHECK(apart.system().law().tangential.mu == 0.5);
  CHECK(apart.system().wall_law().tangential.mu == 0.0);
  CHECK(apart.system().wall_law().normal.kn == apart.system().law().normal.kn);
}

namespace {
/// The error a Wet2 scene of `text` stops with ("" when it builds).
std::string scene_error(const std::string& text) {
  const Config c = config(text);
  try {
    Wet2 s(c);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("supply_interval_reaches_the_supply_layer_and_defaults_to_each_grain_at_once") {
  const Wet2 each(config(small_scene));
  CHECK(each.effect<scene::Supply>().layer->settings().interval == 0.0);
  const Wet2 batched(config(std::string(small_scene) + "[supply]\ninterval = \"10 ms\"\n"));
  CHECK(batched.effect<scene::Supply>().layer->settings().interval == doctest::Approx(0.01).epsilon(1e-12));
}

TEST_CASE("original_volume_falls_by_exactly_the_original_grains_lost") {
  // Fig. 5.11's share: the original grains' solid volume in the domain (2D: per m, the disks in a
  // slab one diameter thick) starts as the whole bed and loses exactly what leaves untagged
  Wet2 s(config(small_scene));
  const double d = 2e-3;
  const auto& p = s.system().particles();
  double bed = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) bed += dem::sphere_volume(p.radius[i]) / d;
  CHECK(s.original_volume() == doctest::Approx(bed).epsilon(1e-14));
  s.advance(0.05);
  double lost = 0.0, supplied = 0.0, in_domain = 0.0;
  for (const auto& e : s.system().erosion_log())
    if (e.tag == dem::GrainTag::original) lost += e.volume / d;
  for (std::size_t i = 0; i < p.size(); ++i) {
    in_domain += dem::sphere_volume(p.radius[i]) / d;
    if (p.tag[i] == dem::GrainTag::supplied) supplied += dem::sphere_volume(p.radius[i]) / d;
  }
  REQUIRE(lost > 0.0);  // the slot drains the small bed within 0.05 s
  CHECK(supplied > 0.0);
  CHECK(bed - s.original_volume() == doctest::Approx(lost).epsilon(1e-12));
  CHECK(s.original_volume() + supplied == doctest::Approx(in_domain).epsilon(1e-14));
}

TEST_CASE("scene_schema_rejects_a_defect_wider_than_the_box") {
  std::string t = small_scene;
  t.replace(t.find("size = \"8 mm\""), 13, "size = \"30 mm\"");
  const std::string m = scene_error(t);
  CHECK(m.find("defect.size") != std::string::npos);
  CHECK(m.find("test.toml:") == 0);
}

TEST_CASE("keys_of_an_effect_the_scene_does_not_list_are_named_with_their_line") {
  // the small scene's [water] depth = "10 mm" is on line 20 of its text
  CHECK(scene::keys_without_their_effect(config(small_scene)).empty());
  CHECK(scene::keys_without_their_effect(config(small_scene, R"(["gravity", "walls", "buoyancy"])")).empty());
  const auto dry = scene::keys_without_their_effect(config(small_scene, R"(["gravity", "walls"])"));
  REQUIRE(dry.size() == 1);
  CHECK(dry[0] == "test.toml:20: key 'water.depth' has no effect: the scene's effects do not include darcy or buoyancy");
  std::string t = small_scene;
  t += "[supply]\nthickness = \"8 mm\"\n";
  const auto no_supply = scene::keys_without_their_effect(config(t, R"(["gravity", "walls", "darcy", "buoyancy"])"));
  REQUIRE(no_supply.size() == 1);
  CHECK(no_supply[0].find("key 'supply.thickness' has no effect: the scene's effects do not include supply") !=
        std::string::npos);
}

TEST_CASE("save_then_restore_continues_bit_identically") {
  const Config c = config(small_scene);
  Wet2 a(c);
  a.advance(0.01);
  io::ArchiveWriter w;
  a.save(w);
  io::ArchiveReader r(w.finish(), "mem");
  Wet2 b(c, r);
  r.expect_end();
  io::ArchiveWriter w2;
  b.save(w2);
  io::ArchiveReader r2(w2.finish(), "mem");
  Wet2 a2(c, r2);  // a's twin through the same path
  a2.advance(0.01);
  b.advance(0.01);
  REQUIRE(a2.system().size() == b.system().size());
  for (std::size_t i = 0; i < b.system().size(); ++i) {
    REQUIRE(a2.system().particles().id[i] == b.system().particles().id[i]);
    CHECK(a2.system().particles().position[i] == b.system().particles().position[i]);
  }
  CHECK(a2.water_volume() == b.water_volume());
  CHECK(a2.sand_volume() == b.sand_volume());
}

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("sinkhole_test_scene_" + name);
  std::filesystem::remove_all(d);
  return d;
}

// The small scene with sync points and checkpoints every 10 ms, run to 40 ms.
std::string run_text() {
  std::string t = small_scene;
  t.replace(t.find("duration = \"0.05 s\""), 19, "duration = \"0.04 s\"");
  t += "[output]\nevery = \"0.002 s\"\nsync_every = \"0.01 s\"\ncheckpoint_every = \"0.01 s\"\n";
  // a measurement sphere in the bed beside the slot, and a head probe at its centre
  t += "[[probe]]\nkind = \"sphere\"\nname = \"bed\"\ncentre = [\"5 mm\", \"6 mm\"]\nradius = \"3 mm\"\n";
  t += "[[probe]]\nkind = \"head\"\nname = \"h\"\npoint = [\"5 mm\", \"6 mm\"]\n";
  return t;
}

}  // namespace

TEST_CASE("a_timed_run_writes_its_step_timing_and_the_results_of_an_untimed_one") {
  const std::string text = run_text();  // sync points every 10 ms: the System is rebuilt there
  const Config c = scene::load_scene_config(text, "run.toml");
  scene::RunOptions o;
  o.progress = false;
  o.out = fresh_dir("untimed");
  const auto plain = scene::run_scene<Wet2>(c, text, o);
  scene::RunOptions t = o;
  t.out = fresh_dir("timed");
  t.timing = true;
  const auto timed = scene::run_scene<Wet2>(c, text, t);
  CHECK(slurp(o.out / "timeseries.csv") == slurp(t.out / "timeseries.csv"));
  CHECK(timed.sand_rate == plain.sand_rate);
  CHECK_FALSE(std::filesystem::exists(o.out / "timing.txt"));
  const std::string table = slurp(t.out / "timing.txt");
  for (const char* row : {"DEM step timing", "pairs", "walls + kick", "neighbour", "other"})
    CHECK_MESSAGE(table.find(row) != std::string::npos, row);
  // every step of the run is booked, across the Systems rebuilt at the sync points (not only
  // the last 10 ms)
  const double dt = Wet2(c).system().time_step();
  const double steps = std::stod(table.substr(table.find(": ") + 2));
  CHECK(steps * dt == doctest::Approx(timed.simulated_seconds).epsilon(0.01));
}

TEST_CASE("docs_scenes_md_lists_the_current_schema") {
  const std::string doc = slurp(std::filesystem::path(SINKHOLE_SOURCE_DIR) / "docs" / "scenes.md");
  const std::string table = scene::schema_markdown(scene::scene_schema());
  CHECK_MESSAGE(doc.find("<!-- keys:begin -->\n" + table + "<!-- keys:end -->") != std::string::npos,
                "regenerate the key table of docs/scenes.md with sinkhole-run --schema");
}

TEST_CASE("a_run_stopped_after_a_checkpoint_and_resumed_matches_the_uninterrupted_run") {
  const std::string text = run_text();
  const Config c = scene::load_scene_config(text, "run.toml");
  scene::RunOptions o;
  o.progress = false;
  o.out = fresh_dir("whole");
  const auto whole = scene::run_scene<Wet2>(c, text, o);
  CHECK(whole.completed);
  CHECK(whole.per_unit_width);
  CHECK(whole.simulated_seconds == doctest::Approx(0.04).epsilon(1e-6));

  scene::RunOptions k = o;
  k.out = fresh_dir("killed");
  k.stop_after_sync = [](double t) { return t > 0.015; };  // "killed" after the checkpoint at 20 ms
  const auto part = scene::run_scene<Wet2>(c, text, k);
  CHECK_FALSE(part.completed);
  CHECK(std::filesystem::exists(k.out / "checkpoint.bin"));
  CHECK_FALSE(std::filesystem::exists(k.out / "summary.json"));
  scene::RunOptions r = o;
  r.out = k.out;
  r.resume = true;
  const auto resumed = scene::run_scene<Wet2>(c, text, r);
  CHECK(resumed.completed);
  const std::string a = slurp(o.out / "timeseries.csv"), b = slurp(k.out / "timeseries.csv");
  CHECK(a.size() > 200);
  CHECK(a == b);
  CHECK(resumed.sand_rate == whole.sand_rate);
  CHECK(resumed.water_rate == whole.water_rate);
  CHECK(resumed.grains == whole.grains);

  // summary.json holds exactly the keys of issue 5
  const std::string js = slurp(o.out / "summary.json");
  std::set<std::string> keys;
  for (std::size_t p = js.find("\n  \""); p != std::string::npos; p = js.find("\n  \"", p + 1))
    keys.insert(js.substr(p + 4, js.find('"', p + 4) - p - 4));
  CHECK(keys == std::set<std::string>{"sand_rate", "water_rate", "window", "ratio", "erosion_angle_deg", "max_re",
                                      "grains", "simulated_seconds", "wall_seconds", "particle_steps_per_s", "events",
                                      "per_unit_width"});
  CHECK(whole.water_rate > 0.0);  // water drains through the slot

  // the probes' columns: a physical porosity, compression on average under the bed's weight (the
  // bed drains into the slot, so some rows hold no contact in the sphere), a head between the slot
  // (0, the datum) and the reservoir surface (14 + 10 mm)
  std::istringstream rows(a);
  std::string header, line;
  std::getline(rows, header);
  CHECK(header.find(",bed_porosity,bed_sxx,bed_syy,bed_sxy,bed_vx,bed_vy,bed_grains,h_head") != std::string::npos);
  std::vector<std::string> names;
  {
    std::istringstream h(header);
    for (std::string key; std::getline(h, key, ',');) names.push_back(key);
  }
  double syy_sum = 0.0;
  int n_rows = 0;
  while (std::getline(rows, line)) {
    std::istringstream v(line);
    std::map<std::string, double> row;
    std::string value;
    for (std::size_t k = 0; k < names.size() && std::getline(v, value, ','); ++k) row[names[k]] = std::stod(value);
    REQUIRE(row.size() == names.size());
    CHECK(row["bed_porosity"] > 0.1);  // areal voidage of a disk packing: about 0.2-0.3
    CHECK(row["bed_porosity"] < 0.4);
    CHECK(row["bed_grains"] >= 3);
    CHECK(row["h_head"] > 0.0);
    CHECK(row["h_head"] < 0.0245);
    syy_sum += row["bed_syy"];
    ++n_rows;
  }
  CHECK(n_rows == 21);  // every 2 ms over 40 ms, and t = 0
  CHECK(syy_sum / n_rows > 0.0);
}

TEST_CASE("the_accuracy_preset_sets_the_defaults_and_explicit_keys_win") {
  std::string t = small_scene;
  t.insert(t.find("dimension = 2"), "accuracy = \"fast\"\n");
  t += "[darcy]\ninterval = \"0.01 s\"\n";
  const Config c = config(t);
  const auto& fast = scene::accuracy_preset("fast");
  CHECK(c.number("contact.time_step_safety") == doctest::Approx(fast.time_step_safety));
  CHECK(c.si("darcy.cell_size") == doctest::Approx(fast.cell_size_diameters * 2e-3));
  CHECK_FALSE(c.given("darcy.cell_size"));
  CHECK(c.si("darcy.interval") == doctest::Approx(0.01));  // the file's own value
}

TEST_CASE("a_scene_type_refuses_a_scene_file_that_names_another_drag_closure") {
  // the closure is a template parameter of DarcyFlow; darcy.closure must name the type's
  const std::string m = scene_error(std::string(small_scene) + "[darcy]\nclosure = \"ergun-wenyu\"\n");
  CHECK(m.find("test.toml:") == 0);
  CHECK(m.find("darcy.closure") != std::string::npos);
  CHECK(m.find("darcy-consistent") != std::string::npos);
}

TEST_CASE("darcy_relative_flux_with_the_forchheimer_law_is_an_error_naming_the_key_and_its_line") {
  const std::string m = scene_error(std::string(small_scene) + "[darcy]\nrelative_flux = true\nflow_law = \"forchheimer\"\n");
  CHECK(m.find("test.toml:") == 0);
  CHECK(m.find("darcy.relative_flux") != std::string::npos);
  CHECK(m.find("Darcy's law") != std::string::npos);
  CHECK(scene_error(std::string(small_scene) + "[darcy]\nrelative_flux = true\n").empty());  // alone it builds
}

TEST_CASE("a_measurement_radius_without_the_measurement_sphere_map_is_an_error_naming_the_key_and_its_line") {
  const std::string m = scene_error(std::string(small_scene) + "[darcy]\nmeasurement_radius = \"4 mm\"\n");
  CHECK(m.find("test.toml:") == 0);
  CHECK(m.find("darcy.measurement_radius") != std::string::npos);
  CHECK(m.find("measurement-sphere") != std::string::npos);
  const Wet2 s(config(std::string(small_scene) + "[darcy]\nmeasurement_radius = \"4 mm\"\nporosity_map = \"measurement-sphere\"\n"));
  const auto& porosity = s.effect<Wet2::DarcyEffect>().coupling().settings().porosity;
  CHECK(porosity.method == coupling::PorosityMethod::measurement_sphere);
  CHECK(porosity.measurement_radius == doctest::Approx(4e-3).epsilon(1e-12));
}

// A bed cut by a plane boundary at a known angle from the defect's wall, supplied grains above it
// and as a two-grain layer over the untouched rim: the fit gives the boundary's angle, not the rim's.
TEST_CASE("the_erosion_angle_is_the_slope_of_the_boundary_not_the_rim_of_the_crater") {
  for (const double angle : {35.0, 60.0}) {
    CAPTURE(angle);
    scene::SceneGeometry<3> g;
    g.hi = Vec<3>(0.030, 0.025, 0.045);
    g.diameter = 1.5e-3;
    g.place = scene::DefectPlace::side;
    g.defect_elevation = 0.007;
    const double d = g.diameter, top = 0.027, slope = std::tan(angle * constants::pi / 180.0);
    dem::Particles<3> p;
    for (double x = 0.5 * d; x < 0.030; x += d)
      for (double y = 0.5 * d; y < 0.025; y += d)
        for (double z = 0.5 * d; z < top + 2.0 * d; z += d) {
          const double boundary = std::min(top, 0.004 + slope * x);
          p.add(Vec<3>(x, y, z), 0.5 * d, 2650.0, Vec<3>::Zero(),
                z < boundary ? dem::GrainTag::original : dem::GrainTag::supplied);
        }
    CHECK(scene::erosion_angle_deg<3>(p, g) == doctest::Approx(angle).epsilon(0.06));
  }
}
