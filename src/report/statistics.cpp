#include "workcell/report/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

namespace workcell::report::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// above this many degrees of freedom the Cornish-Fisher expansion of t is more accurate than the
// incomplete beta, whose log-gamma differences lose digits as df grows
constexpr double kLargeDf = 2000;
// the sign test sums binomial coefficients exactly in integers up to this many pairs (sums < 2^53)
constexpr std::size_t kExactSignTest = 50;

// Continued fraction of I_x(a, b) (the form that converges for x < (a + 1) / (a + b + 2)), evaluated
// by the modified Lentz method: 1 / (1 + c1 / (1 + c2 / (1 + ...))).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kTolerance = 4 * std::numeric_limits<double>::epsilon();
  constexpr int kMaxTerms = 20000;
  double value = kTiny;
  double c = kTiny;
  double d = 0;
  for (int j = 1; j <= kMaxTerms; ++j) {
    double numerator = 1;
    if (j > 1) {
      const int k = j - 1;
      if (k % 2 == 1) {
        const double m = (k - 1) / 2;
        numerator = -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
      } else {
        const double m = k / 2;
        numerator = m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
      }
    }
    d = 1 + numerator * d;
    if (std::abs(d) < kTiny) d = kTiny;
    d = 1 / d;
    c = 1 + numerator / c;
    if (std::abs(c) < kTiny) c = kTiny;
    const double delta = c * d;
    value *= delta;
    if (std::abs(delta - 1) < kTolerance) break;
  }
  return value;
}

// I_x(a, b) with y = 1 - x given separately, so that callers who know y exactly keep its digits.
double incompleteBetaXY(double a, double b, double x, double y) {
  if (x <= 0) return 0;
  if (y <= 0) return 1;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log(y);
  const double front = std::exp(log_front);
  if (x < (a + 1) / (a + b + 2)) return front * betaContinuedFraction(a, b, x) / a;
  return 1 - front * betaContinuedFraction(b, a, y) / b;
}

// P[T > t] for t >= 0 and T ~ Student t with df degrees of freedom.
double studentUpperTail(double t, double df) {
  const double t2 = t * t;
  return 0.5 * incompleteBetaXY(df / 2, 0.5, df / (df + t2), t2 / (df + t2));
}

// P[Z <= x] for a standard normal Z; erfc keeps the lower tail accurate far out.
double normalCdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// Bisection of a decreasing function f on [lo, hi] for f = target, run until the bracket cannot shrink.
template <typename F>
double bisectDecreasing(F f, double target, double lo, double hi) {
  for (int i = 0; i < 400; ++i) {
    const double mid = lo + (hi - lo) / 2;
    if (mid <= lo || mid >= hi) break;
    if (f(mid) > target) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo + (hi - lo) / 2;
}

// Cornish-Fisher expansion of the t quantile in powers of 1/df around the normal quantile z
// (Abramowitz and Stegun 26.7.5).
double studentTExpansion(double z, double df) {
  const double z2 = z * z;
  const double z3 = z2 * z;
  const double z5 = z3 * z2;
  const double z7 = z5 * z2;
  const double z9 = z7 * z2;
  const double g1 = (z3 + z) / 4;
  const double g2 = (5 * z5 + 16 * z3 + 3 * z) / 96;
  const double g3 = (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / 384;
  const double g4 = (79 * z9 + 776 * z7 + 1482 * z5 - 1920 * z3 - 945 * z) / 92160;
  return z + (g1 + (g2 + (g3 + g4 / df) / df) / df) / df;
}

}  // namespace

std::uint64_t SplitMix64::next() {
  state_ += 0x9e3779b97f4a7c15ULL;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64::below(std::uint64_t n) { return multiplyShift(next(), n); }

std::uint64_t multiplyShift(std::uint64_t word, std::uint64_t n) {
  // high 64 bits of the 128-bit product, from 32-bit halves (no compiler extension needed)
  constexpr std::uint64_t kLow = 0xffffffffULL;
  const std::uint64_t w_hi = word >> 32;
  const std::uint64_t w_lo = word & kLow;
  const std::uint64_t n_hi = n >> 32;
  const std::uint64_t n_lo = n & kLow;
  const std::uint64_t lo_lo = w_lo * n_lo;
  const std::uint64_t hi_lo = w_hi * n_lo;
  const std::uint64_t lo_hi = w_lo * n_hi;
  const std::uint64_t hi_hi = w_hi * n_hi;
  const std::uint64_t middle = (lo_lo >> 32) + (hi_lo & kLow) + (lo_hi & kLow);
  return hi_hi + (hi_lo >> 32) + (lo_hi >> 32) + (middle >> 32);
}

double mean(std::span<const double> values) {
  if (values.empty()) return kNaN;
  double sum = 0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double sampleStdDev(std::span<const double> values) {
  if (values.size() < 2) return 0;
  const double m = mean(values);
  double squares = 0;
  for (const double v : values) squares += (v - m) * (v - m);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

double incompleteBeta(double a, double b, double x) {
  if (!(a > 0) || !(b > 0) || !(x >= 0 && x <= 1)) return kNaN;
  return incompleteBetaXY(a, b, x, 1 - x);
}

double normalQuantile(double p) {
  if (!(p > 0 && p < 1)) return kNaN;
  if (p == 0.5) return 0;
  // solve in the lower tail, where Phi keeps its digits; the upper half by symmetry
  if (p > 0.5) return -normalQuantile(1 - p);
  return -bisectDecreasing([](double x) { return normalCdf(-x); }, p, 0, 40);
}

double studentTQuantile(double p, double df) {
  if (!(p > 0 && p < 1) || !(df > 0)) return kNaN;
  if (p == 0.5) return 0;
  if (p < 0.5) return -studentTQuantile(1 - p, df);
  if (df >= kLargeDf) return studentTExpansion(normalQuantile(p), df);
  const double tail = 1 - p;
  // grow the bracket until it holds the quantile, then halve it
  double lo = 0;
  double hi = 1;
  while (studentUpperTail(hi, df) > tail && hi < 1e300) {
    lo = hi;
    hi *= 2;
  }
  return bisectDecreasing([df](double t) { return studentUpperTail(t, df); }, tail, lo, hi);
}

Interval meanConfidenceInterval(std::span<const double> values, double level) {
  const double m = mean(values);
  if (values.size() < 2) return {m, m};
  const auto n = static_cast<double>(values.size());
  const double half = studentTQuantile((1 + level) / 2, n - 1) * sampleStdDev(values) / std::sqrt(n);
  return {m - half, m + half};
}

Interval pairedBootstrapInterval(std::span<const double> differences, std::uint64_t seed, std::size_t resamples,
                                 double level) {
  if (differences.empty() || resamples == 0 || !(level > 0 && level < 1)) return {};
  if (!std::all_of(differences.begin(), differences.end(), [](double d) { return std::isfinite(d); })) return {};
  // every resample of equal differences has that mean; rounding of the sum must not say otherwise
  if (std::all_of(differences.begin(), differences.end(), [&](double d) { return d == differences.front(); })) {
    return {differences.front(), differences.front()};
  }
  SplitMix64 rng(seed);
  const std::size_t n = differences.size();
  std::vector<double> means(resamples);
  for (double& m : means) {
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += differences[rng.below(n)];
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  // the small epsilon keeps 10000 * 0.025 = 250.00000000000003 (or 249.99999999999997) at 250
  const auto outside = std::min(
      resamples - 1, static_cast<std::size_t>(std::floor(static_cast<double>(resamples) * (1 - level) / 2 + 1e-9)));
  const std::size_t upper = std::max(outside, resamples - 1 - outside);
  return {means[std::min(outside, upper)], means[upper]};
}

double signTestP(std::size_t wins, std::size_t losses) {
  const std::size_t n = wins + losses;
  if (n == 0) return 1;
  const std::size_t k = std::min(wins, losses);
  if (n <= kExactSignTest) {
    // sum of C(n, i) for i <= k, exact; p = sum / 2^(n-1)
    std::uint64_t coefficient = 1;
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i <= k; ++i) {
      sum += coefficient;
      coefficient = coefficient * (n - i) / (i + 1);
    }
    return std::min(1.0, std::ldexp(static_cast<double>(sum), 1 - static_cast<int>(n)));
  }
  // log of the largest term C(n, k) / 2^n, then the smaller terms as ratios to it
  const auto nd = static_cast<double>(n);
  const auto kd = static_cast<double>(k);
  const double log_top = std::lgamma(nd + 1) - std::lgamma(kd + 1) - std::lgamma(nd - kd + 1) - nd * std::numbers::ln2;
  double ratio = 1;
  double ratios = 1;
  for (std::size_t i = k; i > 0; --i) {
    ratio *= static_cast<double>(i) / static_cast<double>(n - i + 1);
    ratios += ratio;
    if (ratio < ratios * 1e-17) break;
  }
  return std::min(1.0, 2 * std::exp(log_top + std::log(ratios)));
}

double quantileSorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) return kNaN;
  const double h = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const auto below = static_cast<std::size_t>(std::floor(h));
  if (below + 1 >= sorted.size()) return sorted.back();
  const double fraction = h - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[below + 1] - sorted[below]);
}

BoxSummary boxSummary(std::span<const double> values) {
  BoxSummary box;
  if (values.empty()) return box;
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  box.q1 = quantileSorted(sorted, 0.25);
  box.median = quantileSorted(sorted, 0.5);
  box.q3 = quantileSorted(sorted, 0.75);
  const double reach = 1.5 * (box.q3 - box.q1);
  const double fence_lo = box.q1 - reach;
  const double fence_hi = box.q3 + reach;
  box.whisker_lo = box.q1;
  box.whisker_hi = box.q3;
  for (const double v : sorted) {
    if (v < fence_lo || v > fence_hi) {
      box.outliers.push_back(v);
    } else {
      box.whisker_lo = std::min(box.whisker_lo, v);
      box.whisker_hi = std::max(box.whisker_hi, v);
    }
  }
  return box;
}

}  // namespace workcell::report::stats
