// Statistics of sweeps: means, confidence intervals, a paired bootstrap and a sign test. Pure functions;
// the bootstrap draws from a generator defined here, so its intervals are the same bits on every platform.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace workcell::report::stats {

/// Resamples of the paired bootstrap unless told otherwise.
inline constexpr std::size_t kBootstrapResamples = 10000;

/// A closed interval [lo, hi]; NaN bounds when there was nothing to estimate from.
struct Interval {
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
  /// True when both bounds are numbers and lo <= value <= hi.
  [[nodiscard]] bool contains(double value) const { return lo <= value && value <= hi; }
};

/// SplitMix64 (Steele, Lea and Flood 2014): a 64-bit state advanced by a Weyl constant and mixed. Fully
/// specified here, unlike the standard distributions, so the same seed draws the same numbers everywhere.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  /// The next 64-bit word.
  std::uint64_t next();
  /// An index in [0, n) by multiply-shift of the next word (n > 0).
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t state_;
};

/// floor(word * n / 2^64): maps a uniform 64-bit word to [0, n) without division or a loop.
std::uint64_t multiplyShift(std::uint64_t word, std::uint64_t n);

/// Arithmetic mean; NaN for no values.
double mean(std::span<const double> values);
/// Sample standard deviation (divisor n - 1); 0 for fewer than two values.
double sampleStdDev(std::span<const double> values);

/// Regularised incomplete beta function I_x(a, b) for a, b > 0 and 0 <= x <= 1 (NaN otherwise).
double incompleteBeta(double a, double b, double x);
/// Quantile of the standard normal distribution for 0 < p < 1 (NaN otherwise).
double normalQuantile(double p);
/// Quantile of Student's t distribution with df > 0 degrees of freedom (infinity: the normal) for
/// 0 < p < 1; NaN otherwise. studentTQuantile(0.975, 9) = 2.26216...
double studentTQuantile(double p, double df);

/// Confidence interval of the mean, mean -/+ t_{(1+level)/2, n-1} * sd / sqrt(n); [mean, mean] for one
/// value, NaN bounds for none.
Interval meanConfidenceInterval(std::span<const double> values, double level = 0.95);

/// Percentile bootstrap interval of the mean of paired differences: `resamples` resamples of n
/// differences drawn with replacement by SplitMix64(seed); the bounds are the order statistics of the
/// resample means that leave floor(resamples * (1 - level) / 2) means outside on each side. NaN bounds for
/// no differences (or a non-finite one), [d, d] when all are d.
Interval pairedBootstrapInterval(std::span<const double> differences, std::uint64_t seed,
                                 std::size_t resamples = kBootstrapResamples, double level = 0.95);

/// Two-sided exact sign test over the non-tied pairs: min(1, 2 P[X <= min(wins, losses)]) with
/// X ~ Binomial(wins + losses, 1/2); 1 when there are no such pairs. Exact up to 50 pairs, in log space
/// beyond (accurate for hundreds of thousands).
double signTestP(std::size_t wins, std::size_t losses);

/// Quantile of sorted values with linear interpolation between order statistics (Hyndman and Fan type
/// 7, as R and NumPy do by default); NaN for no values.
double quantileSorted(std::span<const double> sorted, double p);

/// What a box plot draws of a sample.
struct BoxSummary {
  double q1 = std::numeric_limits<double>::quiet_NaN();          ///< first quartile
  double median = std::numeric_limits<double>::quiet_NaN();      ///< second quartile
  double q3 = std::numeric_limits<double>::quiet_NaN();          ///< third quartile
  double whisker_lo = std::numeric_limits<double>::quiet_NaN();  ///< smallest value >= q1 - 1.5 IQR
  double whisker_hi = std::numeric_limits<double>::quiet_NaN();  ///< largest value <= q3 + 1.5 IQR
  std::vector<double> outliers;                                  ///< values beyond the whiskers, ascending
};

/// The box plot of values (any order); NaN fields for no values.
BoxSummary boxSummary(std::span<const double> values);

}  // namespace workcell::report::stats
