// GAE on short sequences computed by hand, with a time-limit truncation
// (bootstrap folded into the reward), a termination (no bootstrap) and an
// unfinished last episode (bootstrap from its next observation).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "gae.hpp"

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}

TEST_CASE("GAE: truncation, termination and an open last episode by hand", "[gae]") {
  // Episodes: [t0, t1] truncated at t1; [t2, t3] terminated at t3; [t4] open.
  const double rewards[] = {1, 2, 3, 4, 5};
  const double values[] = {0.5, 1.0, 1.5, 2.0, 2.5};
  // V(next_obs): only t1 (truncated) and t4 (open) may be read; NaN elsewhere
  // proves the others are not.
  const double next_values[] = {kNaN, 10.0, kNaN, kNaN, 3.0};
  const uint8_t term[] = {0, 0, 0, 1, 0}, trunc[] = {0, 1, 0, 0, 0};
  const bool needed[] = {false, true, false, false, true};
  for (long t = 0; t < 5; ++t) CHECK(aidrl::ppo::needs_next_value(t, 5, term, trunc) == needed[t]);

  double adv[5], ret[5];
  aidrl::ppo::compute_gae(5, rewards, values, next_values, term, trunc, {0.9, 0.8}, adv, ret);
  // t4: 5 + 0.9*3 - 2.5 = 5.2.        t3: 4 - 2 = 2 (terminal).
  // t2: 3 + 0.9*2 - 1.5 = 3.3, + 0.72*2 = 4.74.
  // t1: reward 2 + 0.9*10 = 11, episode over: 11 - 1 = 10.
  // t0: 1 + 0.9*1 - 0.5 = 1.4, + 0.72*10 = 8.6.
  const double want_adv[] = {8.6, 10.0, 4.74, 2.0, 5.2};
  for (int t = 0; t < 5; ++t) {
    INFO("t = " << t);
    CHECK(adv[t] == Approx(want_adv[t]).epsilon(1e-14));
    CHECK(ret[t] == Approx(want_adv[t] + values[t]).epsilon(1e-14));
  }
}

TEST_CASE("GAE: gamma = lambda = 1 gives Monte Carlo returns to the episode end", "[gae]") {
  const double rewards[] = {1, 2, 3, 4, 5};
  const double values[] = {0.5, 1.0, 1.5, 2.0, 2.5};
  const double next_values[] = {kNaN, 10.0, kNaN, kNaN, 3.0};
  const uint8_t term[] = {0, 0, 0, 1, 0}, trunc[] = {0, 1, 0, 0, 0};
  double adv[5], ret[5];
  aidrl::ppo::compute_gae(5, rewards, values, next_values, term, trunc, {1.0, 1.0}, adv, ret);
  const double want_ret[] = {1 + 2 + 10, 2 + 10, 3 + 4, 4, 5 + 3};
  for (int t = 0; t < 5; ++t) CHECK(ret[t] == Approx(want_ret[t]).epsilon(1e-14));
}

TEST_CASE("GAE: lambda = 0 is the one-step TD error", "[gae]") {
  const double rewards[] = {1, -1, 2};
  const double values[] = {0.3, 0.2, 0.1};
  const double next_values[] = {kNaN, kNaN, 0.7};
  const uint8_t term[] = {0, 0, 0}, trunc[] = {0, 0, 0};
  double adv[3], ret[3];
  aidrl::ppo::compute_gae(3, rewards, values, next_values, term, trunc, {0.5, 0.0}, adv, ret);
  CHECK(adv[0] == Approx(1 + 0.5 * 0.2 - 0.3));
  CHECK(adv[1] == Approx(-1 + 0.5 * 0.1 - 0.2));
  CHECK(adv[2] == Approx(2 + 0.5 * 0.7 - 0.1));
}

TEST_CASE("GAE: a terminated last step never reads its next value", "[gae]") {
  const double rewards[] = {1, 1};
  const double values[] = {0.0, 0.0};
  const double next_values[] = {kNaN, kNaN};
  const uint8_t term[] = {0, 1}, trunc[] = {0, 1};  // both flags: termination wins
  double adv[2], ret[2];
  aidrl::ppo::compute_gae(2, rewards, values, next_values, term, trunc, {0.9, 0.9}, adv, ret);
  CHECK(adv[1] == 1.0);
  CHECK(adv[0] == Approx(1 + 0.81));
}

TEST_CASE("explained variance: by hand, NaN for constant returns, and independent of memory alignment",
          "[gae]") {
  const double values[] = {1, 2, 3, 4}, returns[] = {2, 2, 4, 4};
  // Var(r) = 1; r - v = {1, 0, 1, 0}: Var = 0.25; 1 - 0.25 / 1.
  CHECK(aidrl::ppo::explained_variance(4, values, returns) == 0.75);
  const double flat[] = {3, 3, 3, 3};
  CHECK(std::isnan(aidrl::ppo::explained_variance(4, values, flat)));

  // Rollouts of returns far from zero with a small spread (as the double
  // tank's are), where the grouping of a sum shows in the last digits. A
  // resumed run holds the same numbers at other addresses: every placement
  // must give the same bits.
  const long n = 1000;
  std::vector<double> v(n), r(n), v_store(n + 8), r_store(n + 8);
  double x = 0.1234567;
  int placements_differing = 0;
  for (int rollout = 0; rollout < 50; ++rollout) {
    for (long i = 0; i < n; ++i) {
      x = std::fmod(x * 997.0 + 0.71, 1.0);
      r[i] = -300.0 - 20.0 * rollout + 5.0 * x;
      v[i] = r[i] + 0.5 * std::sin(static_cast<double>(i + rollout));
    }
    double first = 0.0;
    for (int offset = 0; offset < 8; ++offset) {
      std::copy(v.begin(), v.end(), v_store.begin() + offset);
      std::copy(r.begin(), r.end(), r_store.begin() + offset);
      const double ev = aidrl::ppo::explained_variance(n, v_store.data() + offset, r_store.data() + offset);
      if (offset == 0) first = ev;
      placements_differing += std::memcmp(&ev, &first, sizeof ev) != 0;
    }
  }
  CHECK(placements_differing == 0);
}
