// Statistics for the benchmarks: the median of runs, and a sign test for
// runs taken in turn. Header-only, so that tests check it directly.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace strider::bench {

// The median of `s` (the upper one of an even count); `s` not empty.
inline double median(std::vector<double> s) {
  std::nth_element(s.begin(), s.begin() + long(s.size() / 2), s.end());
  return s[s.size() / 2];
}

// P(X ≥ k) for X ~ Binomial(n, p), 0 < p < 1.
inline double binomial_tail(int n, int k, double p) {
  if (k <= 0) return 1;  // exactly, where the sum would round below it
  double sum = 0;
  for (int i = k; i <= n; ++i)
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) + i * std::log(p) + (n - i) * std::log1p(-p));
  return std::min(1.0, sum);
}

// Rounds of three runs taken in turn: A, B, then A again. If B runs like A,
// the three times of a round are exchangeable and B is the slowest of the
// three with chance 1/3, and the fastest with chance 1/3, whatever the
// distribution of the times and however the load drifts between rounds.
// `p_slower` is the chance of B being the slowest in at least as many
// rounds as it was, were B no slower than A: small when B is slower.
struct TurnsSignTest {
  int rounds = 0, b_slowest = 0, b_fastest = 0;
  double p_slower = 1, p_faster = 1;
};

// a, b, a_again: the times of each round's three runs, one entry per round.
inline TurnsSignTest sign_test_in_turns(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& a_again) {
  TurnsSignTest t;
  t.rounds = int(std::min({a.size(), b.size(), a_again.size()}));
  for (size_t r = 0; r < size_t(t.rounds); ++r) {
    t.b_slowest += b[r] > std::max(a[r], a_again[r]);
    t.b_fastest += b[r] < std::min(a[r], a_again[r]);
  }
  t.p_slower = binomial_tail(t.rounds, t.b_slowest, 1.0 / 3);
  t.p_faster = binomial_tail(t.rounds, t.b_fastest, 1.0 / 3);
  return t;
}

}  // namespace strider::bench
