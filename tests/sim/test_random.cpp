// The seeded normals that vision noise is drawn from have the shape the noise settings promise.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "vsss/sim/random.h"

using vsss::sim::Rng;

TEST_CASE("normal draws have mean 0, deviation 1, Gaussian tails and uncorrelated neighbours") {
  Rng rng(11);
  constexpr int kDraws = 400000;
  double sum = 0.0, sum2 = 0.0, neighbours = 0.0, previous = 0.0;
  int beyond1 = 0, beyond2 = 0, beyond3 = 0;
  for (int k = 0; k < kDraws; ++k) {
    const double x = rng.normal();
    REQUIRE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
    neighbours +=
        x * previous;  // each pair's two numbers, and one pair's last and the next's first
    previous = x;
    beyond1 += std::abs(x) > 1.0;
    beyond2 += std::abs(x) > 2.0;
    beyond3 += std::abs(x) > 3.0;
  }
  const double n = kDraws;
  CHECK(std::abs(sum / n) < 0.01);  // standard error 0.0016
  CHECK(std::sqrt(sum2 / n) == Approx(1.0).epsilon(0.01));
  CHECK(std::abs(neighbours / n) < 0.01);
  CHECK(beyond1 / n == Approx(0.3173).margin(0.003));  // two-sided tail masses of N(0, 1)
  CHECK(beyond2 / n == Approx(0.0455).margin(0.0015));
  CHECK(beyond3 / n == Approx(0.0027).margin(0.0004));
}

TEST_CASE("the same seed gives the same normal draws") {
  Rng a(5), b(5), c(6);
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    const double x = a.normal();
    REQUIRE(x == b.normal());
    differs = differs || x != c.normal();
  }
  CHECK(differs);
}
