// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The signal processing behind the constrictions: the ideal low-pass filter
// against a reference built on Eigen's FFT, and the strong minima of a
// filtered concavity curve on curves whose answer is known.  No mesh here:
// a light translation unit.

#include <Reeb_skeleton/Refinement/internal/Constriction_refinement.h>
#include <Reeb_skeleton/Refinement/low_pass_filter.h>

#include <unsupported/Eigen/FFT>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_filters {

namespace {

namespace RS = Reeb_skeleton;

// The filter as its header defines it: the ideal filter on the even
// extension of length 2n, where `cutoff` cycles over n samples are
// 2 cutoff cycles; every bin above 2 cutoff (and its mirror) set to zero.
std::vector<double> fft_reference(const std::vector<double>& x, std::size_t cutoff)
{
  const std::size_t n = x.size(), m = 2 * n;
  std::vector<double> ext(m);
  for(std::size_t t = 0; t < n; ++t) ext[t] = ext[m - 1 - t] = x[t];
  Eigen::FFT<double> fft;
  std::vector<std::complex<double> > spectrum;
  fft.fwd(spectrum, ext);
  const std::size_t keep = std::min<std::size_t>(2 * cutoff, n);
  for(std::size_t k = 0; k < m; ++k) {
    const std::size_t f = std::min(k, m - k); // frequency of bin k
    if(f > keep || (f == n && keep < n)) spectrum[k] = 0.;
  }
  std::vector<double> back;
  fft.inv(back, spectrum);
  return std::vector<double>(back.begin(), back.begin() + std::ptrdiff_t(n));
}

double max_gap(const std::vector<double>& a, const std::vector<double>& b)
{
  double g = 0.;
  for(std::size_t i = 0; i < a.size(); ++i) g = std::max(g, std::abs(a[i] - b[i]));
  return g;
}

} // namespace

TEST_CASE("the ideal low-pass filter equals the FFT filter of the even extension", "[filters][low-pass]")
{
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0., 1.);
  // Lengths with large prime factors (the header's reason not to use the FFT), cutoffs from 0 to beyond n.
  for(std::size_t n : {3, 4, 7, 16, 31, 97, 128, 211, 500}) {
    std::vector<double> x(n);
    for(double& v : x) v = noise(rng);
    for(std::size_t cutoff : {std::size_t(0), std::size_t(1), std::size_t(2), std::size_t(5), std::size_t(10),
                              n / 2, n, 3 * n}) {
      INFO("n " << n << " cutoff " << cutoff);
      CHECK(max_gap(RS::ideal_low_pass_filter(x, cutoff), fft_reference(x, cutoff)) < 1e-10);
    }
  }
}

TEST_CASE("low-pass filter: what it keeps and what it removes", "[filters][low-pass]")
{
  const std::size_t n = 200;
  std::vector<double> slow(n), fast(n), sum(n);
  const double pi = 3.14159265358979323846;
  for(std::size_t t = 0; t < n; ++t) {
    const double a = pi * (double(t) + 0.5) / double(n);
    slow[t] = std::cos(4. * a);  // 2 cycles over n: kept by cutoff >= 2
    fast[t] = std::cos(60. * a); // 30 cycles: removed by cutoff < 15
    sum[t] = 0.3 + slow[t] + fast[t];
  }
  const std::vector<double> y = RS::ideal_low_pass_filter(sum, 10);
  for(std::size_t t = 0; t < n; ++t) REQUIRE(y[t] == Approx(0.3 + slow[t]).margin(1e-9));
  // A cutoff of 0 gives the mean, the largest cutoffs the signal itself.
  for(double v : RS::ideal_low_pass_filter(sum, 0)) REQUIRE(v == Approx(0.3).margin(1e-9));
  CHECK(max_gap(RS::ideal_low_pass_filter(sum, n), sum) < 1e-9);
  // 2 cutoff must not wrap around (it used to give the mean for 2^63).
  const std::size_t huge = std::numeric_limits<std::size_t>::max() / 2 + 1;
  CHECK(max_gap(RS::ideal_low_pass_filter(sum, huge), sum) < 1e-9);
  CHECK(max_gap(RS::ideal_low_pass_filter(sum, std::numeric_limits<std::size_t>::max()), sum) < 1e-9);
}

TEST_CASE("strong minima: deep and prominent minima only", "[filters][minima]")
{
  using RS::internal::strong_minima;
  // Two dips: -1 at 20, -0.3 at 60; a flat shoulder at 80.
  std::vector<double> g(100, 0.);
  auto dip = [&](std::size_t c, double depth, double width) {
    for(std::size_t t = 0; t < g.size(); ++t)
      g[t] += depth * std::exp(-0.5 * std::pow((double(t) - double(c)) / width, 2.));
  };
  dip(20, -1., 4.);
  dip(60, -0.3, 4.);
  CHECK(strong_minima(g, 0.5, 0.5) == std::vector<std::size_t>{20});
  CHECK(strong_minima(g, 0.2, 0.2) == (std::vector<std::size_t>{20, 60}));
  // A ripple on the flank of the deep dip: a local minimum, deep enough,
  // not prominent (it rises 0.017 to its left, far below 0.5 of the depth).
  std::vector<double> r = g;
  r[26] -= 0.15;
  REQUIRE(r[26] < r[25]);
  REQUIRE(r[26] < r[27]);
  auto has = [](const std::vector<std::size_t>& m, std::size_t t) { return std::find(m.begin(), m.end(), t) != m.end(); };
  CHECK(has(strong_minima(r, 0.1, 0.), 26)); // deep enough: only its prominence rejects it
  const std::vector<std::size_t> m = strong_minima(r, 0.1, 0.5);
  CHECK(!has(m, 26));
  CHECK(has(m, 20));
  // Nothing below zero, or a monotone curve: no minimum; the ends never count.
  CHECK(strong_minima(std::vector<double>(50, 0.1), 0.5, 0.5).empty());
  std::vector<double> ramp(50);
  for(std::size_t t = 0; t < ramp.size(); ++t) ramp[t] = -double(t);
  CHECK(strong_minima(ramp, 0.5, 0.5).empty());
  CHECK(strong_minima({-1., -2.}, 0.5, 0.5).empty());
}

} // namespace test_filters
