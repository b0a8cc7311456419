// Guards: a NaN or infinite is caught at the next step with the step number, the grain id and the
// quantity named (sinkhole::Error, never a silent NaN); the time-step guard warns above the
// safety factor and refuses a step above the stability limit sqrt(m_min / k_max).
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include "sinkhole/dem.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;
using namespace dem_test;

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinite = std::numeric_limits<double>::infinity();

// A small resting row of grains on a floor, 10 steps taken.
template <int Dim>
System<Dim> row() {
  SystemSettings s;
  s.threads = 1;
  System<Dim> sys(table_5_1_law<Dim>(), table_5_1_law<Dim>(), Domain<Dim>{}, s);
  sys.add_wall(Wall<Dim>::plane(Vec<Dim>::Zero(), Vec<Dim>::Unit(Dim - 1)));
  for (int k = 0; k < 5; ++k) {
    Vec<Dim> x = Vec<Dim>::Zero();
    x[0] = k * 2.1 * r;
    x[Dim - 1] = r;
    sys.add_grain(x, r, 2650.0);
  }
  sys.set_time_step(sys.auto_time_step());
  Gravity<Dim> g;
  sys.run(10, g);
  return sys;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

template <int Dim>
void check_caught(const char* quantity, double bad) {
  auto sys = row<Dim>();
  auto& p = sys.particles();
  const std::size_t i = 3;
  const GrainId id = p.id[i];
  const std::string q = quantity;
  if (q == "velocity") p.velocity[i][0] = bad;
  if (q == "position") p.position[i][Dim - 1] = bad;
  if (q == "spin") {
    if constexpr (Dim == 2) p.spin[i] = bad;
    else p.spin[i][1] = bad;
  }
  Gravity<Dim> g;
  const std::string msg = error_of([&] { sys.step(g); });
  INFO("Dim=", Dim, " ", quantity, " = ", bad, ": ", msg);
  CHECK(msg.find(std::string("non-finite ") + quantity) != std::string::npos);
  CHECK(msg.find("grain id " + std::to_string(id)) != std::string::npos);
  CHECK(msg.find("at step 11") != std::string::npos);
}

// An effect that returns a NaN force for one grain from step `at` on.
template <int Dim>
struct PoisonedForce {
  GrainId victim;
  std::size_t at;
  std::size_t step = 0;
  template <class S>
  void pre_force(S& s) { step = s.step_count() + 1; }
  void add_force(const Particles<Dim>& p, std::size_t i, Vec<Dim>& f, Spin<Dim>&) const {
    if (p.id[i] == victim && step >= at) f[0] += not_a_number;
  }
};

}  // namespace

TEST_CASE("nan_or_inf_in_a_grain_is_an_error_naming_step_grain_and_quantity") {
  for (double bad : {not_a_number, infinite}) {
    check_caught<2>("velocity", bad);
    check_caught<3>("velocity", bad);
    check_caught<2>("position", bad);
    check_caught<3>("position", bad);
    check_caught<2>("spin", bad);
    check_caught<3>("spin", bad);
  }
}

TEST_CASE("nan_force_from_an_effect_is_an_error_at_that_step") {
  auto sys = row<3>();
  const GrainId victim = sys.particles().id[2];
  PoisonedForce<3> poison{victim, 15};
  Gravity<3> g;
  sys.run(4, g, poison);  // steps 11..14 fine
  const std::string msg = error_of([&] { sys.step(g, poison); });
  INFO(msg);
  CHECK(msg.find("non-finite force") != std::string::npos);
  CHECK(msg.find("grain id " + std::to_string(victim)) != std::string::npos);
  CHECK(msg.find("at step 15") != std::string::npos);
}

TEST_CASE("time_step_guard_warns_above_the_safety_factor_and_refuses_above_the_limit") {
  auto sys = row<2>();
  const double limit = sys.stability_limit();
  const double m = 2650.0 * sphere_volume(r);
  CHECK(limit == doctest::Approx(std::sqrt(m / 1e8)));
  CHECK(sys.auto_time_step() == doctest::Approx(0.2 * limit));
  // below the safety factor: silent
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  sys.set_time_step(0.19 * limit);
  const std::string quiet = captured.str();
  // between the safety factor and the limit: accepted with a warning
  sys.set_time_step(0.6 * limit);
  const std::string warned = captured.str();
  std::cerr.rdbuf(old);
  CHECK(quiet.empty());
  CHECK(warned.find("warning") != std::string::npos);
  CHECK(warned.find("safety factor") != std::string::npos);
  CHECK(sys.time_step() == doctest::Approx(0.6 * limit));
  CHECK(check_time_step(0.6 * limit, m, 1e8, 0.2, false) == TimeStepCheck::above_safety);
  CHECK(check_time_step(0.1 * limit, m, 1e8, 0.2, false) == TimeStepCheck::ok);
  // above the limit: refused, naming the limit
  CHECK_THROWS_WITH_AS(sys.set_time_step(1.01 * limit), doctest::Contains("exceeds the stability limit"), Error);
  CHECK_THROWS_AS(sys.set_time_step(-1.0), Error);
  CHECK_THROWS_AS(sys.set_time_step(not_a_number), Error);
}

TEST_CASE("time_step_guard_rechecks_when_a_lighter_grain_or_stiffer_law_arrives") {
  auto sys = row<3>();
  sys.set_time_step(0.9 * sys.stability_limit());  // (warns) accepted for these grains
  sys.add_grain(Vec<3>(0.0, 0.0, 0.01), 0.2 * r, 2650.0);  // 125x lighter: limit / 11
  Gravity<3> g;
  CHECK_THROWS_WITH_AS(sys.step(g), doctest::Contains("stability limit"), Error);
  auto sys2 = row<3>();
  sys2.set_time_step(0.5 * sys2.stability_limit());
  LinearLaw<3> stiff = table_5_1_law<3>();
  stiff.normal.kn = 1e10;
  sys2.set_law(stiff);
  CHECK_THROWS_WITH_AS(sys2.step(g), doctest::Contains("stability limit"), Error);
}

TEST_CASE("time_step_guard_warns_once_per_step_not_at_every_recheck") {
  // a supply layer re-inserts grains every few steps: each insertion re-checks dt, but the same
  // dt / limit must not warn again (a long run's log would be that one line, thousands of times)
  auto sys = row<3>();
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  sys.set_time_step(0.5 * sys.stability_limit());
  const auto once = captured.str().size();
  Gravity<3> g;
  for (int k = 0; k < 3; ++k) {
    sys.add_grain(Vec<3>(0.01 * k, 0.0, 0.02), r, 2650.0);  // same mass: same limit
    sys.step(g);
  }
  const auto after_same = captured.str().size();
  sys.add_grain(Vec<3>(0.0, 0.01, 0.02), 0.8 * r, 2650.0);  // lighter: dt is now 0.70 of the limit
  sys.step(g);
  const std::string all = captured.str();
  std::cerr.rdbuf(old);
  CHECK(once > 0);
  CHECK(after_same == once);
  CHECK(all.size() > after_same);  // a new, larger ratio warns again
  CHECK(all.find(" is 0.69") != std::string::npos);
}
