#pragma once
// Numerical quadrature on doubles (light header, no Boost): adaptive Gauss–Kronrod (G7–K15)
// with an absolute/relative tolerance, and fixed n-point Gauss–Legendre rules. Used by the
// free-fall arch discharge (Eq. 6.24) and the jet-onset force integrals (Eqs. 8.2–8.6), and as
// the accuracy knob of the accuracy-cost study (tolerance, point count).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "../core/error.hpp"

namespace sinkhole::analytical::quadrature {

/// Result of a quadrature: the value, an error estimate and the number of integrand calls.
struct Result {
  double value = 0.0;
  double error_estimate = 0.0;
  std::size_t evaluations = 0;
  bool converged = true;
};

namespace detail {
// Kronrod 15-point abscissae (the odd ones are the Gauss 7-point nodes) and weights on [-1, 1].
inline constexpr double xgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                  0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                  0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                  0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
inline constexpr double wgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                  0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                  0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                  0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
inline constexpr double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                 0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Segment {
  double a, b, value, error;
};

template <class F>
Segment gauss_kronrod_15(F& f, double a, double b) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  double kronrod = fc * wgk[7], gauss = fc * wg[3];
  for (int j = 0; j < 7; ++j) {
    const double dx = h * xgk[j];
    const double f1 = f(c - dx), f2 = f(c + dx);
    kronrod += wgk[j] * (f1 + f2);
    if (j % 2 == 1) gauss += wg[j / 2] * (f1 + f2);
  }
  return {a, b, kronrod * h, std::abs((kronrod - gauss) * h)};
}
}  // namespace detail

/// Adaptive Gauss–Kronrod G7–K15 on [a, b]: bisects the segment with the largest error estimate
/// until the summed estimate is <= max(abs_tol, rel_tol * |value|) or max_segments is reached
/// (then converged = false). The integrand must be finite on [a, b] (endpoints are not sampled).
template <class F>
Result integrate(F&& f, double a, double b, double abs_tol = 1e-12, double rel_tol = 1e-10,
                 std::size_t max_segments = 2000) {
  require(std::isfinite(a) && std::isfinite(b), "quadrature: the interval ends must be finite");
  require(abs_tol > 0.0 || rel_tol > 0.0, "quadrature: a positive tolerance is required");
  Result r;
  if (a == b) return r;
  std::vector<detail::Segment> segs;
  segs.reserve(64);
  segs.push_back(detail::gauss_kronrod_15(f, a, b));
  r.evaluations = 15;
  double value = segs[0].value, error = segs[0].error;
  auto worst = [](const detail::Segment& x, const detail::Segment& y) { return x.error < y.error; };
  while (error > std::max(abs_tol, rel_tol * std::abs(value))) {
    if (segs.size() >= max_segments) {
      r.converged = false;
      break;
    }
    std::pop_heap(segs.begin(), segs.end(), worst);
    const detail::Segment s = segs.back();
    segs.pop_back();
    const double m = 0.5 * (s.a + s.b);
    const detail::Segment left = detail::gauss_kronrod_15(f, s.a, m);
    const detail::Segment right = detail::gauss_kronrod_15(f, m, s.b);
    r.evaluations += 30;
    segs.push_back(left);
    std::push_heap(segs.begin(), segs.end(), worst);
    segs.push_back(right);
    std::push_heap(segs.begin(), segs.end(), worst);
    // Re-sum (not incrementally) to keep round-off out of the running totals.
    value = 0.0;
    error = 0.0;
    for (const auto& x : segs) {
      value += x.value;
      error += x.error;
    }
  }
  r.value = value;
  r.error_estimate = error;
  return r;
}

/// Nodes and weights of the n-point Gauss–Legendre rule on [-1, 1] (Newton on P_n).
struct GaussLegendreRule {
  std::vector<double> nodes, weights;
};

inline GaussLegendreRule gauss_legendre_rule(int n) {
  require(n >= 1, "quadrature: the Gauss–Legendre point count must be >= 1");
  GaussLegendreRule rule;
  rule.nodes.resize(static_cast<std::size_t>(n));
  rule.weights.resize(static_cast<std::size_t>(n));
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    rule.nodes[static_cast<std::size_t>(i)] = -x;
    rule.nodes[static_cast<std::size_t>(n - 1 - i)] = x;
    rule.weights[static_cast<std::size_t>(i)] = w;
    rule.weights[static_cast<std::size_t>(n - 1 - i)] = w;
  }
  if (n % 2 == 1) rule.nodes[static_cast<std::size_t>(n / 2)] = 0.0;
  return rule;
}

/// Integral of f over [a, b] with a precomputed Gauss–Legendre rule.
template <class F>
double integrate_fixed(F&& f, double a, double b, const GaussLegendreRule& rule) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) sum += rule.weights[i] * f(c + h * rule.nodes[i]);
  return sum * h;
}

}  // namespace sinkhole::analytical::quadrature
