#include "workcell/report/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>
#include <vector>

namespace workcell::report::stats {
namespace {

// Tests that the mean and the sample standard deviation match hand-computed values.
TEST(Statistics, MeanAndSampleStdDev) {
  // 60 62 61 63 64: sum 310, mean 62; squared deviations 4 0 1 1 4 = 10, variance 10 / 4 = 2.5
  const std::vector<double> v = {60, 62, 61, 63, 64};
  EXPECT_DOUBLE_EQ(mean(v), 62.0);
  EXPECT_DOUBLE_EQ(sampleStdDev(v), std::sqrt(2.5));
}

// Tests that no values have a NaN mean and fewer than two a zero standard deviation.
TEST(Statistics, DegenerateMeanAndStdDev) {
  EXPECT_TRUE(std::isnan(mean(std::vector<double>{})));
  EXPECT_EQ(sampleStdDev(std::vector<double>{}), 0.0);
  EXPECT_EQ(sampleStdDev(std::vector<double>{7.5}), 0.0);
  EXPECT_DOUBLE_EQ(mean(std::vector<double>{7.5}), 7.5);
}

// Tests the incompleteBeta against closed forms: I_x(1,1) = x, I_x(a,1) = x^a, I_x(1,b) = 1-(1-x)^b,
// I_x(2,2) = 3x^2 - 2x^3 and I_{1/2}(a,a) = 1/2.
TEST(Statistics, IncompleteBetaClosedForms) {
  for (const double x : {0.0, 0.05, 0.3, 0.5, 0.77, 0.999, 1.0}) {
    EXPECT_NEAR(incompleteBeta(1, 1, x), x, 1e-14) << x;
    EXPECT_NEAR(incompleteBeta(3.5, 1, x), std::pow(x, 3.5), 1e-14) << x;
    EXPECT_NEAR(incompleteBeta(1, 4, x), 1 - std::pow(1 - x, 4), 1e-14) << x;
    EXPECT_NEAR(incompleteBeta(2, 2, x), 3 * x * x - 2 * x * x * x, 1e-14) << x;
  }
  for (const double a : {0.5, 1.0, 7.0, 250.0}) EXPECT_NEAR(incompleteBeta(a, a, 0.5), 0.5, 1e-13) << a;
  EXPECT_TRUE(std::isnan(incompleteBeta(0, 1, 0.5)));
  EXPECT_TRUE(std::isnan(incompleteBeta(1, 1, 1.5)));
}

// Tests the t quantile against tabulated values, its symmetry and its normal limit.
TEST(Statistics, StudentTQuantileMatchesTables) {
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.7062, 5e-5);
  EXPECT_NEAR(studentTQuantile(0.975, 2), 4.30265, 5e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 4), 2.77645, 5e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 9), 2.26216, 5e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 99), 1.98422, 5e-6);
  EXPECT_NEAR(studentTQuantile(0.995, 10), 3.16927, 5e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 1e9), 1.95996, 5e-6);
  EXPECT_NEAR(studentTQuantile(0.975, INFINITY), 1.959963985, 1e-9);
  EXPECT_NEAR(normalQuantile(0.975), 1.959963985, 1e-9);
  EXPECT_NEAR(normalQuantile(0.995), 2.575829304, 1e-9);
  // t with one degree of freedom is the Cauchy distribution: quantile tan(pi (p - 1/2))
  EXPECT_NEAR(studentTQuantile(0.9, 1), std::tan(std::numbers::pi * 0.4), 1e-9);
  EXPECT_DOUBLE_EQ(studentTQuantile(0.025, 9), -studentTQuantile(0.975, 9));
  EXPECT_EQ(studentTQuantile(0.5, 3), 0.0);
  EXPECT_TRUE(std::isnan(studentTQuantile(1.0, 3)));
  EXPECT_TRUE(std::isnan(studentTQuantile(0.975, 0)));
}

// Tests that the quantile falls with df, with no jump where the large-df expansion takes over.
TEST(Statistics, StudentTQuantileIsSmoothInDf) {
  double previous = INFINITY;
  for (double df = 1; df < 1e7; df *= 1.37) {
    const double t = studentTQuantile(0.975, df);
    EXPECT_LT(t, previous) << df;
    previous = t;
  }
  // first-order expansion t = z + (z^3 + z) / (4 df) brackets the step across df = 2000
  for (const double df : {1990.0, 1999.0, 2000.0, 2001.0, 2010.0}) {
    const double z = 1.959963984540054;
    EXPECT_NEAR(studentTQuantile(0.975, df), z + (z * z * z + z) / (4 * df), 1e-6) << df;
  }
}

// Tests the t interval of the mean on 1..5: mean 3, sd sqrt(2.5), t(0.975, 4) = 2.776445,
// half width 2.776445 * sqrt(2.5) / sqrt(5) = 1.963243.
TEST(Statistics, MeanConfidenceIntervalByHand) {
  const std::vector<double> v = {1, 2, 3, 4, 5};
  const Interval ci = meanConfidenceInterval(v);
  EXPECT_NEAR(ci.lo, 3 - 1.963243, 1e-6);
  EXPECT_NEAR(ci.hi, 3 + 1.963243, 1e-6);
}

// Tests that one value gives [mean, mean] and none a NaN interval.
TEST(Statistics, MeanConfidenceIntervalDegenerate) {
  const Interval one = meanConfidenceInterval(std::vector<double>{4.25});
  EXPECT_EQ(one.lo, 4.25);
  EXPECT_EQ(one.hi, 4.25);
  const Interval none = meanConfidenceInterval(std::vector<double>{});
  EXPECT_TRUE(std::isnan(none.lo));
  EXPECT_TRUE(std::isnan(none.hi));
  EXPECT_FALSE(none.contains(0));
}

// Tests SplitMix64 against the published reference outputs for seed 0.
TEST(Statistics, SplitMix64ReferenceSequence) {
  SplitMix64 rng(0);
  EXPECT_EQ(rng.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(rng.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(rng.next(), 0x06c45d188009454fULL);
}

// Tests multiply-shift on words whose products are known: floor(w n / 2^64).
TEST(Statistics, MultiplyShiftIsTheHighWordOfTheProduct) {
  EXPECT_EQ(multiplyShift(0, 10), 0U);
  EXPECT_EQ(multiplyShift(~0ULL, 10), 9U);
  EXPECT_EQ(multiplyShift(1ULL << 63, 10), 5U);
  EXPECT_EQ(multiplyShift(1ULL << 62, 7), 1U);        // 7/4
  EXPECT_EQ(multiplyShift(~0ULL, ~0ULL), ~0ULL - 1);  // (2^64-1)^2 / 2^64 = 2^64 - 2 + tiny
  EXPECT_EQ(multiplyShift(0x8000000080000000ULL, 1ULL << 32), 0x80000000ULL);
  // every index is drawn from [0, n)
  SplitMix64 rng(42);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 2000; ++i) {
    const auto k = rng.below(6);
    ASSERT_LT(k, 6U);
    seen.insert(k);
  }
  EXPECT_EQ(seen.size(), 6U);
}

// Tests that the bootstrap gives the same interval bit for bit for the same input and seed.
TEST(Statistics, BootstrapIsReproducible) {
  const std::vector<double> d = {-5, -6, -4, -8, -7, -6.5, -5.25};
  const Interval a = pairedBootstrapInterval(d, 1234);
  const Interval b = pairedBootstrapInterval(d, 1234);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  // the interval lies inside the range of the data and holds the sample mean
  EXPECT_GE(a.lo, -8.0);
  EXPECT_LE(a.hi, -4.0);
  EXPECT_TRUE(a.contains(mean(d)));
  EXPECT_LT(a.lo, a.hi);
}

// Tests that a different seed draws different resamples.
TEST(Statistics, BootstrapSeedMatters) {
  std::vector<double> d;
  for (int i = 0; i < 40; ++i) d.push_back(std::sin(i * 1.7) * 3 + 0.1 * i);
  const Interval a = pairedBootstrapInterval(d, 1);
  const Interval b = pairedBootstrapInterval(d, 2);
  EXPECT_TRUE(a.lo != b.lo || a.hi != b.hi);
}

// Tests bounds that follow from the resampling distribution: for d = {0, 1} the resample mean is 0, 1/2
// or 1 with probabilities 1/4, 1/2, 1/4, so about 2500 of 10000 resamples sit at each end and the
// 250th from either end is 0 and 1. For {0, 0, 3} the mean is 3 with probability 1/27 (about 370 of
// 10000) and 0 with probability 8/27, so the interval is [0, 3].
TEST(Statistics, BootstrapBoundsOfTinySamples) {
  const Interval two = pairedBootstrapInterval(std::vector<double>{0, 1}, 7);
  EXPECT_EQ(two.lo, 0.0);
  EXPECT_EQ(two.hi, 1.0);
  const Interval three = pairedBootstrapInterval(std::vector<double>{0, 0, 3}, 7);
  EXPECT_EQ(three.lo, 0.0);
  EXPECT_EQ(three.hi, 3.0);
}

// Tests that for a large sample the bootstrap interval is close to the t interval.
TEST(Statistics, BootstrapAgreesWithTIntervalOnLargeSamples) {
  std::vector<double> d;
  SplitMix64 rng(99);
  for (int i = 0; i < 400; ++i) d.push_back(static_cast<double>(rng.below(1000)) / 100.0 - 3);
  const Interval boot = pairedBootstrapInterval(d, 5);
  const Interval t = meanConfidenceInterval(d);
  const double width = t.hi - t.lo;
  EXPECT_NEAR(boot.lo, t.lo, 0.1 * width);
  EXPECT_NEAR(boot.hi, t.hi, 0.1 * width);
}

// Tests the degenerate bootstraps: no differences give NaN, equal differences give [d, d] exactly.
TEST(Statistics, BootstrapDegenerateCases) {
  const Interval none = pairedBootstrapInterval(std::vector<double>{}, 3);
  EXPECT_TRUE(std::isnan(none.lo));
  EXPECT_TRUE(std::isnan(none.hi));
  // 0.1 * 3 / 3 is not 0.1 in doubles; the interval must still be exactly 0.1
  const Interval equal = pairedBootstrapInterval(std::vector<double>{0.1, 0.1, 0.1}, 3);
  EXPECT_EQ(equal.lo, 0.1);
  EXPECT_EQ(equal.hi, 0.1);
  const Interval bad = pairedBootstrapInterval(std::vector<double>{1, NAN}, 3);
  EXPECT_TRUE(std::isnan(bad.lo));
}

// Tests the sign test against exact binomial sums: 5-0 gives 2/32, 1-4 gives 2 (1 + 5) / 32,
// 15-5 gives 2 (1 + 20 + 190 + 1140 + 4845 + 15504) / 2^20, and 3-3 is capped at 1.
TEST(Statistics, SignTestByHand) {
  EXPECT_DOUBLE_EQ(signTestP(5, 0), 0.0625);
  EXPECT_DOUBLE_EQ(signTestP(0, 5), 0.0625);
  EXPECT_DOUBLE_EQ(signTestP(1, 4), 0.375);
  EXPECT_DOUBLE_EQ(signTestP(15, 5), 2.0 * 21700 / 1048576);
  EXPECT_DOUBLE_EQ(signTestP(3, 3), 1.0);
  EXPECT_DOUBLE_EQ(signTestP(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(signTestP(1, 0), 1.0);
}

// Tests the log-space sign test on large counts: 49000 vs 51000 is about 6.3 sigma out (normal
// approximation p = 2.6e-10), an even split is 1, and a sweep of 100000 wins underflows to 0 without NaN.
TEST(Statistics, SignTestLargeCounts) {
  const double p = signTestP(49000, 51000);
  EXPECT_GT(p, 2.0e-10);
  EXPECT_LT(p, 3.2e-10);
  EXPECT_EQ(signTestP(50000, 50000), 1.0);
  const double none = signTestP(100000, 0);
  EXPECT_FALSE(std::isnan(none));
  EXPECT_LT(none, 1e-300);
  // the exact and the log-space sums meet at 50 pairs: 20-31 (exact) vs 20-32 (log) must be ordered
  EXPECT_GT(signTestP(20, 30), signTestP(20, 31));
  EXPECT_GT(signTestP(20, 31), signTestP(20, 32));
  // 25-26 in log space: P[X <= 25] for n = 51 is exactly 1/2, so p = 1
  EXPECT_NEAR(signTestP(25, 26), 1.0, 1e-12);
}

// Tests type 7 quantiles and the box plot fences on 1 2 3 4 100: q1 2, median 3, q3 4, IQR 2,
// fences -1 and 7, so 100 is an outlier and the upper whisker ends at 4.
TEST(Statistics, BoxSummaryByHand) {
  const std::vector<double> v = {4, 100, 1, 3, 2};
  const BoxSummary box = boxSummary(v);
  EXPECT_DOUBLE_EQ(box.q1, 2);
  EXPECT_DOUBLE_EQ(box.median, 3);
  EXPECT_DOUBLE_EQ(box.q3, 4);
  EXPECT_DOUBLE_EQ(box.whisker_lo, 1);
  EXPECT_DOUBLE_EQ(box.whisker_hi, 4);
  ASSERT_EQ(box.outliers.size(), 1U);
  EXPECT_DOUBLE_EQ(box.outliers[0], 100);
  // four values: h = 3 p, q1 at 0.75 between 10 and 20
  const std::vector<double> sorted = {10, 20, 30, 40};
  EXPECT_DOUBLE_EQ(quantileSorted(sorted, 0.25), 17.5);
  EXPECT_DOUBLE_EQ(quantileSorted(sorted, 0.5), 25);
  EXPECT_TRUE(std::isnan(boxSummary(std::vector<double>{}).median));
}

}  // namespace
}  // namespace workcell::report::stats
