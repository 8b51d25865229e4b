#pragma once
// The few statistics a tournament report needs: sample moments, a one-sample Student t-test with
// its confidence interval, and the Wilson score interval for a proportion. docs/TOURNAMENT.md
// gives the formulas. The t and normal distributions come from Boost.Math.
#include <cstddef>
#include <optional>
#include <vector>

namespace vsss::app {

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

// Arithmetic mean; 0 for an empty sample.
double mean(const std::vector<double>& x);
// Sample standard deviation (divides by n - 1, Bessel); 0 with fewer than two values.
double sampleSd(const std::vector<double>& x);
// Population standard deviation (divides by n); 0 for an empty sample.
double populationSd(const std::vector<double>& x);

struct TTest {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;  // sample (n - 1)
  double se = 0.0;  // sd / sqrt(n)
  double df = 0.0;  // n - 1
  double mu0 = 0.0;
  // Undefined (nullopt) when the sample has no spread: the statistic would be 0/0 or +-inf.
  std::optional<double> t;
  double p_two_sided = 1.0;  // P(|T| >= |t|) under H0: mean == mu0
  double p_greater = 0.5;    // one-sided, H1: mean > mu0
  double confidence = 0.95;
  Interval ci;  // mean +- t_{df, 1 - alpha/2} * se (collapses to the mean without spread)
};

// One-sample t-test of H0: mean == mu0. Throws std::invalid_argument with fewer than two values
// or a confidence outside (0, 1).
TTest oneSampleTTest(const std::vector<double>& x, double mu0 = 0.0, double confidence = 0.95);

// Two-sided p-value of a t statistic with `df` degrees of freedom (> 0).
double studentTwoSidedP(double t, double df);

// Power of the one-sample two-sided t-test at level `alpha` with n values (>= 2) from a
// population whose mean is `effect` away from mu0 and whose sd is `sd` (> 0): the probability
// that it rejects H0, from the noncentral t distribution (Boost.Math).
double tTestPower(double effect, double sd, long n, double alpha = 0.05);
// The fewest values (>= 2) for which tTestPower reaches `power`; nullopt when the effect is 0
// or more than `cap` values would be needed. sd == 0 needs 2. Throws std::invalid_argument for
// sd < 0 or alpha/power outside (0, 1).
std::optional<long> valuesNeeded(double effect, double sd, double alpha = 0.05, double power = 0.8,
                                 long cap = 100000000);
// The smallest |effect| the test detects with `power` from n values of sd `sd`.
double detectableEffect(double sd, long n, double alpha = 0.05, double power = 0.8);

// Wilson score interval for `successes` out of `n` trials at `confidence`. Throws
// std::invalid_argument when n == 0, successes > n or confidence is outside (0, 1).
Interval wilsonInterval(std::size_t successes, std::size_t n, double confidence = 0.95);

// Exact (Garwood) interval of a Poisson rate: `count` events over `exposure` (> 0, any unit),
// from the chi-square distribution; per unit of exposure.
Interval poissonRateInterval(std::size_t count, double exposure, double confidence = 0.95);

}  // namespace vsss::app
