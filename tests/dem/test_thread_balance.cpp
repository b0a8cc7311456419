// ThreadShares (dem/thread_balance.hpp): the rule that moves the threads' shares toward equal
// measured time, on modelled times; and System with balance_threads: a closing kick that costs
// more on one thread's grains moves that share, with the bits of fixed shares.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "sinkhole/dem.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;

namespace {

// Modelled phase times: thread t needs cost[t] seconds per unit share.
std::vector<double> modelled(const ThreadShares& s, const std::vector<double>& cost) {
  std::vector<double> t(cost.size());
  for (std::size_t k = 0; k < cost.size(); ++k) t[k] = (s.cut[k + 1] - s.cut[k]) * cost[k];
  return t;
}

// The largest time over the mean, minus 1 (the dead band's measure).
double spread(const std::vector<double>& t, const std::vector<double>& off = {}) {
  double mx = 0.0, sum = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double v = t[k] + (off.empty() ? 0.0 : off[k]);
    mx = std::max(mx, v);
    sum += v;
  }
  return mx * static_cast<double>(t.size()) / sum - 1.0;
}

}  // namespace

TEST_CASE("thread_shares_move_half_way_to_equal_times_and_not_within_the_dead_band") {
  ThreadShares s;
  s.reset(2);
  CHECK(s.start(1, 1000) == 500);
  CHECK_FALSE(s.rebalance({1.0, 1.005}));  // within 1%: no move
  CHECK(s.cut[1] == 0.5);
  REQUIRE(s.rebalance({1.0, 3.0}));  // equal times at 0.75: half way
  CHECK(s.cut[1] == doctest::Approx(0.625).epsilon(1e-12));
  CHECK(s.cut[2] == 1.0);
  CHECK_FALSE(s.rebalance({0.0, 1.0}));  // a phase one thread did not run: no move
}

TEST_CASE("thread_shares_converge_to_equal_times_for_two_three_and_four_threads") {
  for (const std::vector<double>& cost : {std::vector<double>{1.0, 2.5}, std::vector<double>{1.0, 1.3, 0.7},
                                          std::vector<double>{2.0, 1.0, 1.0, 1.5}}) {
    ThreadShares s;
    s.reset(cost.size());
    CHECK(spread(modelled(s, cost)) > 0.2);
    for (int window = 0; window < 20; ++window) s.rebalance(modelled(s, cost));
    CHECK(spread(modelled(s, cost)) < 0.01);  // stops inside the 1% dead band
    for (std::size_t k = 0; k < cost.size(); ++k) CHECK(s.cut[k + 1] > s.cut[k]);
  }
}

TEST_CASE("thread_shares_make_up_for_the_work_before_the_phase") {
  // the closing kick after the slabs, no barrier between: thread 0's slabs took 0.55 s, thread
  // 1's 0.5 s, the kick costs 0.1 s per unit share on both: equal totals at shares 0.25 / 0.75
  ThreadShares s;
  s.reset(2);
  const std::vector<double> cost{0.1, 0.1}, slabs{0.55, 0.5};
  for (int window = 0; window < 20; ++window) s.rebalance(modelled(s, cost), nullptr, &slabs);
  CHECK(spread(modelled(s, cost), slabs) < 0.01);
  CHECK(s.cut[1] == doctest::Approx(0.25).epsilon(0.05));
}

TEST_CASE("thread_shares_keep_a_quarter_of_the_equal_share_and_use_the_shares_actually_had") {
  ThreadShares s;
  s.reset(2);
  for (int window = 0; window < 30; ++window) s.rebalance(modelled(s, {1.0, 1000.0}));
  CHECK(s.cut[1] <= 1.0 - 0.125 + 1e-12);  // thread 1 keeps 1/8
  CHECK(s.cut[1] > 0.85);
  // slabs: the cut at 0.5, but thread 0's slabs held 0.6 of the grains; at equal cost per grain
  // the times differ by the pieces, not the rates: the cut stays
  ThreadShares p;
  p.reset(2);
  const std::vector<double> owned{0.6, 0.4};
  CHECK(p.rebalance({0.6, 0.4}, &owned));
  CHECK(p.cut[1] == doctest::Approx(0.5).epsilon(1e-12));
}

namespace {

// A per-grain force that costs far more on the upper half of the storage order (thread 1's
// share of the closing kick while the shares are equal) and adds nothing.
struct CostlyUpperHalf {
  std::size_t n = 0;
  template <int Dim>
  void add_force(const Particles<Dim>& p, std::size_t i, Vec<Dim>& f, Spin<Dim>&) const {
    if (i < n / 2) return;
    double x = p.radius[i];
    for (int k = 0; k < 300; ++k) x = std::sqrt(x + 1.0);  // a dependent chain: ~1 us
    f[0] += 0.0 * x;
  }
};

template <int Dim>
System<Dim> bed(bool balance) {
  SystemSettings s;
  s.threads = 2;
  s.balance_threads = balance;
  const double r = 0.75e-3, spacing = 2.05 * r;
  const int side = Dim == 2 ? 40 : 12, layers = Dim == 2 ? 30 : 12;
  Vec<Dim> hi = Vec<Dim>::Constant(side * spacing);
  std::array<bool, Dim> per{};
  per.fill(true);
  per[Dim - 1] = false;
  auto law = peers_law<Dim>();
  System<Dim> sys(law, law, Domain<Dim>::box(Vec<Dim>::Zero(), hi, per), s);
  sys.add_wall(Wall<Dim>::plane(Vec<Dim>::Zero(), Vec<Dim>::Unit(Dim - 1)));
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::array<int, Dim> c{};
  for (int l = 0; l < layers; ++l) {
    c.fill(0);
    for (;;) {
      Vec<Dim> x;
      for (int a = 0; a < Dim - 1; ++a) x[a] = (c[a] + 0.5) * spacing + 0.02 * r * u(rng);
      x[Dim - 1] = (l + 0.5) * spacing;
      sys.add_grain(x, r * (1.0 + 0.05 * u(rng)), 2650.0);
      int a = 0;
      while (a < Dim - 1 && ++c[a] >= side) { c[a] = 0; ++a; }
      if (a == Dim - 1) break;
    }
  }
  sys.set_time_step(sys.auto_time_step());
  return sys;
}

}  // namespace

TEST_CASE("balancing_moves_the_costly_share_and_keeps_the_bits_of_fixed_shares") {
  auto balanced = bed<3>(true), fixed = bed<3>(false);
  REQUIRE(balanced.size() > 1000);
  Gravity<3> g;
  CostlyUpperHalf costly{balanced.size()};
  for (int k = 0; k < 120; ++k) {
    balanced.step(g, costly);
    fixed.step(g, costly);
  }
  const auto& p = balanced.particles();
  CHECK(std::memcmp(p.position.data(), fixed.particles().position.data(), p.size() * sizeof(p.position[0])) == 0);
  CHECK(std::memcmp(p.velocity.data(), fixed.particles().velocity.data(), p.size() * sizeof(p.velocity[0])) == 0);
  // equal times near 3/4 (thread 0 takes most of the costly half); 7 windows of 16 steps
  REQUIRE(balanced.thread_shares().tail.threads() == 2);
  CHECK(balanced.thread_shares().tail.cut[1] > 0.6);
  CHECK(fixed.thread_shares().tail.threads() == 0);  // never balanced
}
