// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The ideal low-pass filter of Tierny et al. 2006, section 7.3 (eqs. 11-12).

#ifndef REEB_SKELETON_REFINEMENT_LOW_PASS_FILTER_H
#define REEB_SKELETON_REFINEMENT_LOW_PASS_FILTER_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace Reeb_skeleton {

/// Keeps the frequencies of `signal` up to `cutoff` cycles over its length
/// and removes the others (H(f) = 1 for f <= cutoff, 0 above).
///
/// The paper filters the curve as if it were periodic; its two ends are
/// unrelated contours, so the wrap-around jump would ring through the whole
/// curve.  The filter is the ideal one applied to the even (mirrored)
/// extension of length 2n, on which `cutoff` cycles over n samples are
/// `2 cutoff` cycles: its result is the DCT-II of the signal truncated to the
/// terms k = 0 .. 2 cutoff.  Those few terms are evaluated directly, in
/// O(n cutoff): an FFT of the extension (Eigen's kissfft, which the test
/// suite uses as the reference) costs O(n p) when 2n has a large prime
/// factor p, and curve lengths are arbitrary.  A cutoff of 0 gives the mean.
inline std::vector<double> ideal_low_pass_filter(const std::vector<double>& signal, std::size_t cutoff)
{
  const std::size_t n = signal.size();
  if(n < 3) return signal;
  // min(2 cutoff, n - 1) without the overflow of 2 cutoff (a cutoff of 2^63 was 0).
  const std::size_t terms = cutoff >= (n - 1) / 2 + 1 ? n - 1 : std::min(2 * cutoff, n - 1);
  const double pi = 3.14159265358979323846;
  // x_t = c_0 / n + (2 / n) sum_{k=1..terms} c_k cos(pi k (t + 1/2) / n),
  // c_k = sum_t x_t cos(pi k (t + 1/2) / n); cos(k a) by the Chebyshev recurrence.
  std::vector<double> c(terms + 1, 0.);
  for(std::size_t t = 0; t < n; ++t) {
    const double a = pi * (double(t) + 0.5) / double(n);
    const double two_cos = 2. * std::cos(a);
    double prev = 1., cur = std::cos(a);
    c[0] += signal[t];
    for(std::size_t k = 1; k <= terms; ++k) {
      c[k] += signal[t] * cur;
      const double nxt = two_cos * cur - prev;
      prev = cur, cur = nxt;
    }
  }
  std::vector<double> y(n);
  for(std::size_t t = 0; t < n; ++t) {
    const double a = pi * (double(t) + 0.5) / double(n);
    const double two_cos = 2. * std::cos(a);
    double prev = 1., cur = std::cos(a), s = c[0];
    for(std::size_t k = 1; k <= terms; ++k) {
      s += 2. * c[k] * cur;
      const double nxt = two_cos * cur - prev;
      prev = cur, cur = nxt;
    }
    y[t] = s / double(n);
  }
  return y;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REFINEMENT_LOW_PASS_FILTER_H
