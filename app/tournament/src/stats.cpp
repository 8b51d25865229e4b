#include "vsss/app/stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/non_central_t.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace vsss::app {

namespace {

void checkConfidence(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument("confidence must be in (0, 1)");
  }
}

// Sum of squared deviations from the mean.
double sumSquares(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return s;
}

}  // namespace

double mean(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double sampleSd(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  return std::sqrt(sumSquares(x) / static_cast<double>(x.size() - 1));
}

double populationSd(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  return std::sqrt(sumSquares(x) / static_cast<double>(x.size()));
}

double studentTwoSidedP(double t, double df) {
  if (!(df > 0.0)) throw std::invalid_argument("degrees of freedom must be > 0");
  const boost::math::students_t dist(df);
  // The complement keeps precision in the far tail where 1 - cdf would round to 0.
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
}

TTest oneSampleTTest(const std::vector<double>& x, double mu0, double confidence) {
  if (x.size() < 2) throw std::invalid_argument("a t-test needs at least two values");
  checkConfidence(confidence);
  TTest r;
  r.n = x.size();
  r.mean = mean(x);
  r.sd = sampleSd(x);
  r.df = static_cast<double>(r.n - 1);
  r.se = r.sd / std::sqrt(static_cast<double>(r.n));
  r.mu0 = mu0;
  r.confidence = confidence;
  const boost::math::students_t dist(r.df);
  const double half_width =
      boost::math::quantile(boost::math::complement(dist, (1.0 - confidence) / 2.0)) * r.se;
  r.ci = {r.mean - half_width, r.mean + half_width};
  if (r.se > 0.0) {
    const double t = (r.mean - mu0) / r.se;
    r.t = t;
    r.p_two_sided = studentTwoSidedP(t, r.df);
    r.p_greater = boost::math::cdf(boost::math::complement(dist, t));
  } else {
    // No spread: the data are certain. Equal to mu0 is no evidence; different is conclusive.
    const bool equal = r.mean == mu0;
    r.p_two_sided = equal ? 1.0 : 0.0;
    r.p_greater = equal ? 1.0 : (r.mean > mu0 ? 0.0 : 1.0);
  }
  return r;
}

namespace {

void checkPowerArgs(double sd, double alpha, double power) {
  if (!(sd >= 0.0)) throw std::invalid_argument("the sd must be >= 0");
  if (!(alpha > 0.0 && alpha < 1.0)) throw std::invalid_argument("alpha must be in (0, 1)");
  if (!(power > 0.0 && power < 1.0)) throw std::invalid_argument("power must be in (0, 1)");
}

double normalQuantile(double p) {
  return boost::math::quantile(boost::math::normal(), p);
}

}  // namespace

double tTestPower(double effect, double sd, long n, double alpha) {
  checkPowerArgs(sd, alpha, 0.5);
  if (n < 2) throw std::invalid_argument("a t-test needs at least two values");
  if (!(sd > 0.0)) throw std::invalid_argument("the sd must be > 0");
  const double df = static_cast<double>(n - 1);
  const double ncp = std::fabs(effect) * std::sqrt(static_cast<double>(n)) / sd;
  const double crit =
      boost::math::quantile(boost::math::complement(boost::math::students_t(df), alpha / 2.0));
  if (ncp == 0.0) return alpha;
  // Beyond a few thousand degrees of freedom the noncentral t is the normal to 4 digits and
  // Boost's series gets slow: use the normal there.
  if (df > 5000.0) {
    const boost::math::normal z;
    return boost::math::cdf(boost::math::complement(z, crit - ncp)) +
           boost::math::cdf(z, -crit - ncp);
  }
  const boost::math::non_central_t t(df, ncp);
  return boost::math::cdf(boost::math::complement(t, crit)) + boost::math::cdf(t, -crit);
}

std::optional<long> valuesNeeded(double effect, double sd, double alpha, double power, long cap) {
  checkPowerArgs(sd, alpha, power);
  if (effect == 0.0) return std::nullopt;
  if (sd == 0.0) return 2;
  // The normal approximation, then the exact count nearby (the t needs a few more values).
  const double z = normalQuantile(1.0 - alpha / 2.0) + normalQuantile(power);
  const double approx = std::ceil(std::pow(z * sd / std::fabs(effect), 2.0));
  if (approx > static_cast<double>(cap)) return std::nullopt;
  long n = std::max(2L, static_cast<long>(approx));
  while (n > 2 && tTestPower(effect, sd, n - 1, alpha) >= power) --n;
  while (tTestPower(effect, sd, n, alpha) < power) {
    if (++n > cap) return std::nullopt;
  }
  return n;
}

double detectableEffect(double sd, long n, double alpha, double power) {
  checkPowerArgs(sd, alpha, power);
  if (n < 2) throw std::invalid_argument("a t-test needs at least two values");
  if (sd == 0.0) return 0.0;
  // Bisection on the effect: power grows with it.
  double low = 0.0, high = 10.0 * sd;
  for (int i = 0; i < 60; ++i) {
    const double mid = (low + high) / 2.0;
    (tTestPower(mid, sd, n, alpha) >= power ? high : low) = mid;
  }
  return high;
}

Interval wilsonInterval(std::size_t successes, std::size_t n, double confidence) {
  if (n == 0) throw std::invalid_argument("a Wilson interval needs at least one trial");
  if (successes > n) throw std::invalid_argument("more successes than trials");
  checkConfidence(confidence);
  const double z = boost::math::quantile(
      boost::math::complement(boost::math::normal(), (1.0 - confidence) / 2.0));
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2n = z * z / nn;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2n / (4.0 * nn)) / (1.0 + z2n);
  // In exact arithmetic 0/n gives a low end of 0 and n/n a high end of 1; rounding would not.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half),
          successes == n ? 1.0 : std::min(1.0, centre + half)};
}

Interval poissonRateInterval(std::size_t count, double exposure, double confidence) {
  if (!(exposure > 0.0)) throw std::invalid_argument("a Poisson rate needs exposure > 0");
  checkConfidence(confidence);
  const double a = (1.0 - confidence) / 2.0, k = static_cast<double>(count);
  const double low =
      count == 0 ? 0.0 : boost::math::quantile(boost::math::chi_squared(2.0 * k), a) / 2.0;
  const double high =
      boost::math::quantile(boost::math::complement(boost::math::chi_squared(2.0 * k + 2.0), a)) /
      2.0;
  return {low / exposure, high / exposure};
}

}  // namespace vsss::app
