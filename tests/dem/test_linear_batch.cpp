// The batch kernel of the linear law (contact/linear_batch.hpp: System's fast path in GCC x86-64
// and AVX-512 builds), with each input policy (staged rows, gathers), against the law's own
// per-contact evaluation, on random contacts: overlaps, relative motions and stored springs such
// that some contacts stick and some slide, a few fixed grains, periodic images, every damping
// mode and the tensile clip. Same formulas, so the same numbers to round-off.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sinkhole/dem.hpp"
#include "helpers.hpp"

using namespace sinkhole;
using namespace sinkhole::dem;

namespace linear_batch_test {

template <int Dim>
struct Worst {
  double force = 0.0, torque = 0.0, history = 0.0;
  int sliding = 0, sticking = 0, fixed = 0;
};

double component(double s, int) { return s; }
double component(const Vec<3>& s, int a) { return s[a]; }

// Random overlapping pairs (g, g + 1): 2.5 batches of them.
template <int Dim>
struct RandomPairs {
  using V = Vec<Dim>;
  using S = Spin<Dim>;
  using H = typename LinearLaw<Dim>::History;
  static constexpr int n = 5 * static_cast<int>(ContactBatch<Dim>::capacity);
  std::vector<V> x = std::vector<V>(n), v = std::vector<V>(n);
  std::vector<S> w = std::vector<S>(n);
  std::vector<double> rad = std::vector<double>(n), im = std::vector<double>(n);
  std::vector<H> hist = std::vector<H>(n / 2);
  V period, half;

  explicit RandomPairs(unsigned seed);
  /// Batch number `first / capacity` of the pairs.
  void fill(ContactBatch<Dim>& batch, std::uint32_t first) const {
    batch.count = 0;
    for (std::uint32_t p = first; p < std::min<std::uint32_t>(n / 2, first + ContactBatch<Dim>::capacity); ++p) {
      batch.i[batch.count] = 2 * p;
      batch.j[batch.count] = 2 * p + 1;
      batch.q[batch.count] = p;
      ++batch.count;
    }
  }
};

template <int Dim>
RandomPairs<Dim>::RandomPairs(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double r0 = dem_test::r, box = 20 * r0;
  period = V::Constant(box);
  half = V::Constant(0.5 * box);
  period[Dim - 1] = 0.0;  // the last axis is not periodic
  half[Dim - 1] = std::numeric_limits<double>::infinity();
  auto spin = [&](double s) {
    if constexpr (Dim == 3) return S(s * u(rng), s * u(rng), s * u(rng));
    else return S(s * u(rng));
  };
  for (int g = 0; g < n; g += 2) {  // pair (g, g+1): j overlapping i, sometimes across a side
    rad[g] = r0 * (1.0 + 0.3 * u(rng));
    rad[g + 1] = r0 * (1.0 + 0.3 * u(rng));
    V dir;
    for (int a = 0; a < Dim; ++a) dir[a] = u(rng);
    dir.normalize();
    const double dist = (rad[g] + rad[g + 1]) * (1.0 - 0.01 * (0.5 + 0.5 * u(rng)));
    x[g] = V::Constant(0.5 * box);
    x[g][0] = (g % 8 == 0) ? 0.2 * r0 : 0.5 * box;  // near x = 0: j's image is across the side
    x[g + 1] = x[g] - dist * dir;
    if (x[g + 1][0] < 0.0) x[g + 1][0] += box;
    for (int a = 0; a < Dim; ++a) {
      v[g][a] = 0.5 * u(rng);
      v[g + 1][a] = 0.5 * u(rng);
    }
    w[g] = spin(500.0);
    w[g + 1] = spin(500.0);
    const double m = 2650.0 * sphere_volume(r0);
    im[g] = (g % 10 == 4) ? 0.0 : 1.0 / m;
    im[g + 1] = (g % 20 == 4) ? 0.0 : 1.0 / (m * (1.0 + 0.5 * u(rng)));
  }
  for (auto& h : hist)  // springs from 0 to beyond the Coulomb limit (mu fn / ks ~ 1e-6 m)
    for (int a = 0; a < Dim; ++a) h.t[a] = 3e-6 * u(rng);
}

constexpr double test_dt = 1e-7;

// The pairs' batch from `first` on, evaluated by the kernel with the given inputs and variant.
template <int Dim>
void evaluate_pairs(const LinearLaw<Dim>& law, const RandomPairs<Dim>& pairs, std::uint32_t first, bool gathered,
                    KernelIsa isa, ContactBatch<Dim>& batch) {
  const auto& [x, v, w, rad, im, hist, period, half] = pairs;
  pairs.fill(batch, first);
  const bool sqrt_mass = law.normal.damping.mode() == ViscousDamping::Mode::restitution ||
                         law.tangential.damping.mode() == ViscousDamping::Mode::restitution;
  auto evaluate = [&](const auto& in) {
    if (sqrt_mass) evaluate_linear_batch<true>(law, batch, in, test_dt, isa);
    else evaluate_linear_batch<false>(law, batch, in, test_dt, isa);
  };
  if (gathered) {
    evaluate(GatheredContacts<Dim, typename RandomPairs<Dim>::H>(batch, x.data(), v.data(), w.data(), rad.data(),
                                                                 im.data(), hist.data(), period, half));
  } else {
    StagedContacts<Dim> staged;
    staged.stage(batch, x.data(), v.data(), w.data(), rad.data(), im.data(), hist.data(), period, half);
    evaluate(staged);
  }
}

// Largest |a - b| / scale over the random contacts, per output.
template <int Dim>
Worst<Dim> compare(const LinearLaw<Dim>& law, unsigned seed, bool gathered, KernelIsa isa) {
  using V = Vec<Dim>;
  using S = Spin<Dim>;
  using H = typename LinearLaw<Dim>::History;
  const RandomPairs<Dim> pairs(seed);
  const auto& [x, v, w, rad, im, hist, period, half] = pairs;
  const double r0 = dem_test::r, dt = test_dt;
  ContactBatch<Dim> batch;
  Worst<Dim> worst;
  const double fscale = law.normal.kn * 1e-5, tscale = fscale * r0, hscale = 1e-6;
  for (std::uint32_t first = 0; first < static_cast<std::uint32_t>(pairs.n / 2); first += ContactBatch<Dim>::capacity) {
    evaluate_pairs(law, pairs, first, gathered, isa, batch);
    for (std::uint32_t c = 0; c < batch.count; ++c) {
      const std::uint32_t i = batch.i[c], j = batch.j[c], q = batch.q[c];
      V d = x[i] - x[j];
      for (int a = 0; a < Dim; ++a) {
        if (d[a] > half[a]) d[a] -= period[a];
        else if (d[a] < -half[a]) d[a] += period[a];
      }
      ContactKinematics<Dim> k{};
      V f = V::Zero();
      S ti = zero_spin<Dim>(), tj = zero_spin<Dim>();
      H h = hist[q];
      if (grain_pair_kinematics<false, false>(k, d, d.squaredNorm(), rad[i], rad[j], im[i], im[j], v[i], v[j], w[i],
                                               w[j])) {
        EnergyTally e;
        law.template evaluate<false>(k, h, dt, e, f, ti, tj);
        const double fn = f.dot(k.n);
        const double ft = (f - fn * k.n).norm();
        (fn > 0.0 && ft >= law.tangential.mu * fn * (1.0 - 1e-9) ? worst.sliding : worst.sticking)++;
      } else {
        ++worst.fixed;
      }
      for (int a = 0; a < Dim; ++a) {
        worst.force = std::max(worst.force, std::abs(batch.force[a][c] - f[a]) / fscale);
        worst.history = std::max(worst.history, std::abs(batch.history[a][c] - h.t[a]) / hscale);
      }
      for (int a = 0; a < ContactBatch<Dim>::spin_dim; ++a) {
        worst.torque = std::max(worst.torque, std::abs(batch.torque_i[a][c] - component(ti, a)) / tscale);
        worst.torque = std::max(worst.torque, std::abs(batch.torque_j[a][c] - component(tj, a)) / tscale);
      }
    }
  }
  return worst;
}

template <int Dim>
void check_all_damping_modes() {
  for (int mode = 0; mode < 4; ++mode) {
    LinearLaw<Dim> law = table_5_1_law<Dim>();
    if (mode == 1) law = peers_law<Dim>();
    if (mode >= 2) {
      law.normal.damping = ViscousDamping::restitution(0.5);
      law.tangential.damping = ViscousDamping::restitution(0.7);
    }
    law.normal.clip_tensile = mode == 3;
    for (const KernelIsa isa : {KernelIsa::compiled, KernelIsa::avx2, KernelIsa::avx512})
    for (const bool gathered : {false, true}) {
      if (!kernel_isa_available(isa)) continue;
      const Worst<Dim> e = compare<Dim>(law, 17u + static_cast<unsigned>(mode), gathered, isa);
      INFO("Dim ", Dim, " damping mode ", mode, gathered ? ", gathered" : ", staged", " inputs, kernel ",
           kernel_isa_name(isa), ": ", e.sticking, " sticking, ", e.sliding, " sliding, ", e.fixed, " fixed");
      CHECK(e.sliding > 20);
      CHECK(e.sticking > 20);
      CHECK(e.fixed > 0);
      CHECK(e.force < 1e-12);
      CHECK(e.torque < 1e-12);
      CHECK(e.history < 1e-12);
    }
  }
}

// System's sort stages a batch's inputs pair by pair (put_separation, put_rest) where most
// listed pairs touch, and StagedContacts::stage does it after the sort elsewhere; a slab may
// switch from step to step, so the two must give the same bits.
template <int Dim>
void check_staging_in_the_sort_matches_stage() {
  using V = Vec<Dim>;
  using S = Spin<Dim>;
  using H = typename LinearLaw<Dim>::History;
  constexpr int sd = ContactBatch<Dim>::spin_dim;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::uint32_t n = 2 * ContactBatch<Dim>::capacity;
  std::vector<V> x(n), v(n);
  std::vector<S> w(n);
  std::vector<double> rad(n), im(n);
  std::vector<H> hist(n / 2);
  for (std::uint32_t g = 0; g < n; ++g) {
    for (int a = 0; a < Dim; ++a) {
      x[g][a] = 1e-2 * u(rng);
      v[g][a] = u(rng);
    }
    if constexpr (Dim == 3) w[g] = S(300 * u(rng), 300 * u(rng), 300 * u(rng));
    else w[g] = 300 * u(rng);
    rad[g] = 0.75e-3 * (1.0 + 0.3 * u(rng));
    im[g] = 1e5 * (1.0 + u(rng));
  }
  for (auto& h : hist)
    for (int a = 0; a < Dim; ++a) h.t[a] = 1e-6 * u(rng);
  const V period = V::Zero(), half = V::Constant(std::numeric_limits<double>::infinity());
  ContactBatch<Dim> batch;
  StagedContacts<Dim> after, in_sort;
  for (std::uint32_t c = 0; c < ContactBatch<Dim>::capacity; ++c) {
    const std::uint32_t i = 2 * c, j = 2 * c + 1;
    batch.i[c] = i;
    batch.j[c] = j;
    batch.q[c] = c;
    double vi[Dim], vj[Dim], si[sd], sj[sd];
    for (int a = 0; a < Dim; ++a) {
      in_sort.put_separation(a, c, x[i][a] - x[j][a]);
      vi[a] = v[i][a];
      vj[a] = v[j][a];
    }
    for (int a = 0; a < sd; ++a) {
      si[a] = component(w[i], a);
      sj[a] = component(w[j], a);
    }
    in_sort.put_rest(c, vi, si, rad[i], im[i], vj, sj, rad[j], im[j], hist[c].t.data());
  }
  batch.count = ContactBatch<Dim>::capacity;
  after.stage(batch, x.data(), v.data(), w.data(), rad.data(), im.data(), hist.data(), period, half);
  int differ = 0;
  for (std::uint32_t c = 0; c < batch.count; ++c) {
    for (int a = 0; a < Dim; ++a)
      differ += (after.d(a, c) != in_sort.d(a, c)) + (after.dv(a, c) != in_sort.dv(a, c)) +
                (after.hist(a, c) != in_sort.hist(a, c));
    for (int a = 0; a < sd; ++a) differ += after.spin(a, c) != in_sort.spin(a, c);
    differ += (after.ri(c) != in_sort.ri(c)) + (after.rj(c) != in_sort.rj(c)) + (after.imsum(c) != in_sort.imsum(c));
  }
  CHECK(differ == 0);
}

// Every instruction-set variant of the kernel (kernel_isa.hpp) gives the bits of the build's own
// code: the variants contract no multiply-add, so a default build's results do not depend on the
// machine it runs on.
template <int Dim>
int variants_differing_from_compiled() {
  int differ = 0, compared = 0;
  for (int mode = 0; mode < 3; ++mode) {
    LinearLaw<Dim> law = mode == 1 ? peers_law<Dim>() : table_5_1_law<Dim>();
    if (mode == 2) law.normal.damping = ViscousDamping::restitution(0.5);
    const RandomPairs<Dim> pairs(40u + static_cast<unsigned>(mode));
    for (std::uint32_t first = 0; first < static_cast<std::uint32_t>(pairs.n / 2); first += ContactBatch<Dim>::capacity)
      for (const KernelIsa isa : {KernelIsa::avx2, KernelIsa::avx512}) {
        if (!kernel_isa_available(isa)) continue;
        ContactBatch<Dim> reference, variant;
        evaluate_pairs(law, pairs, first, false, KernelIsa::compiled, reference);
        evaluate_pairs(law, pairs, first, false, isa, variant);
        for (std::uint32_t c = 0; c < reference.count; ++c) {
          ++compared;
          for (int a = 0; a < Dim; ++a)
            differ += (reference.force[a][c] != variant.force[a][c]) +
                      (reference.history[a][c] != variant.history[a][c]);
          for (int a = 0; a < ContactBatch<Dim>::spin_dim; ++a)
            differ += (reference.torque_i[a][c] != variant.torque_i[a][c]) +
                      (reference.torque_j[a][c] != variant.torque_j[a][c]);
        }
      }
  }
  MESSAGE("Dim ", Dim, ": ", compared, " contacts compared with the compiled kernel (variants here: ",
          std::string(kernel_isa_available(KernelIsa::avx2) ? "avx2 " : "") +
              (kernel_isa_available(KernelIsa::avx512) ? "avx512" : ""),
          ")");
  return differ;
}

}  // namespace linear_batch_test

TEST_CASE("linear_batch_kernel_matches_the_per_contact_law_2d") { linear_batch_test::check_all_damping_modes<2>(); }
TEST_CASE("linear_batch_kernel_matches_the_per_contact_law_3d") { linear_batch_test::check_all_damping_modes<3>(); }
TEST_CASE("kernel_variants_give_the_bits_of_the_compiled_kernel") {
  CHECK(linear_batch_test::variants_differing_from_compiled<2>() == 0);
  CHECK(linear_batch_test::variants_differing_from_compiled<3>() == 0);
}
TEST_CASE("a_kernel_variant_the_machine_lacks_is_a_clear_error") {
  CHECK(choose_kernel_isa(nullptr) == active_kernel_isa());
  CHECK(choose_kernel_isa("compiled") == KernelIsa::compiled);
  CHECK_THROWS_WITH_AS(choose_kernel_isa("sse5"), doctest::Contains("not a kernel variant"), Error);
  if (!kernel_isa_available(KernelIsa::avx512))
    CHECK_THROWS_WITH_AS(choose_kernel_isa("avx512"), doctest::Contains("cannot run it"), Error);
}
TEST_CASE("staging_in_the_sort_gives_the_bits_of_stage") {
  linear_batch_test::check_staging_in_the_sort_matches_stage<2>();
  linear_batch_test::check_staging_in_the_sort_matches_stage<3>();
}
