// The off-policy learners' replay buffer: ring order, uniform sampling with
// the generator's own draws, termination flags, and a state round trip
// that samples the same batches as the buffer it was saved from.
#include <catch2/catch.hpp>

#include <aidrl/sdk/error.hpp>

#include <vector>

#include "offpolicy/replay_buffer.hpp"

namespace {

using aidrl::offpolicy::Batch;
using aidrl::offpolicy::ReplayBuffer;

/** Adds transition k: obs (k, -k), action k/10, reward k, next obs (k+1, -k-1). */
void add_numbered(ReplayBuffer &b, int k, bool terminated = false) {
  const float obs[2] = {float(k), float(-k)}, next[2] = {float(k + 1), float(-k - 1)};
  const float action[1] = {float(k) / 10};
  b.add(obs, action, float(k), next, terminated);
}

std::vector<uint8_t> saved(const ReplayBuffer &b) {
  aidrl::learner_state::BlobWriter counter;
  b.write(counter);
  std::vector<uint8_t> bytes(counter.size());
  aidrl::learner_state::BlobWriter w(bytes.data());
  b.write(w);
  return bytes;
}

}  // namespace

TEST_CASE("replay buffer: a sample is a stored transition, whole", "[replay]") {
  ReplayBuffer b(2, 1, 100);
  for (int k = 0; k < 10; ++k) add_numbered(b, k, k == 4);
  Batch batch;
  batch.reserve(2, 1, 64);
  aidrl::nn::Rng rng(7);
  b.sample(rng, 64, batch);
  std::vector<int> seen(10, 0);
  for (int j = 0; j < 64; ++j) {
    const int k = int(batch.reward[j]);
    REQUIRE(k >= 0);
    REQUIRE(k < 10);
    ++seen[k];
    CHECK(batch.obs(0, j) == float(k));
    CHECK(batch.obs(1, j) == float(-k));
    CHECK(batch.action(0, j) == float(k) / 10);
    CHECK(batch.next_obs(0, j) == float(k + 1));
    CHECK(batch.not_done[j] == (k == 4 ? 0.0f : 1.0f));
  }
  // Uniform with replacement: every one of 10 transitions appears in 64 draws
  // (the chance of missing one is below 1e-2 per seed; seed 7 hits all).
  for (int k = 0; k < 10; ++k) CHECK(seen[k] > 0);
}

TEST_CASE("replay buffer: sampling draws rng.below(size) per column", "[replay]") {
  ReplayBuffer b(2, 1, 100);
  for (int k = 0; k < 37; ++k) add_numbered(b, k);
  Batch batch;
  batch.reserve(2, 1, 5);
  aidrl::nn::Rng rng(11), same(11);
  b.sample(rng, 5, batch);
  for (int j = 0; j < 5; ++j) CHECK(batch.reward[j] == float(same.below(37)));
  CHECK(rng.bits() == same.bits());  // no other draws
}

TEST_CASE("replay buffer: full, it overwrites the oldest", "[replay]") {
  ReplayBuffer b(2, 1, 4);
  for (int k = 0; k < 6; ++k) add_numbered(b, k);
  CHECK(b.size() == 4);
  CHECK(b.added() == 6);
  Batch batch;
  batch.reserve(2, 1, 200);
  aidrl::nn::Rng rng(3);
  b.sample(rng, 200, batch);
  for (int j = 0; j < 200; ++j) CHECK(batch.reward[j] >= 2.0f);  // 0 and 1 were overwritten
}

TEST_CASE("replay buffer: a saved buffer samples what the original samples", "[replay]") {
  ReplayBuffer b(2, 1, 8);
  for (int k = 0; k < 11; ++k) add_numbered(b, k, k % 3 == 0);  // wrapped around
  const std::vector<uint8_t> bytes = saved(b);
  aidrl::learner_state::BlobReader r(bytes.data(), bytes.size());
  ReplayBuffer copy = ReplayBuffer::read(r, 2, 1, 8);
  CHECK(r.remaining() == 0);
  CHECK(copy.size() == 8);
  CHECK(copy.added() == 11);
  // Both continue alike: the same next write slot and the same draws.
  add_numbered(b, 11);
  add_numbered(copy, 11);
  CHECK(saved(copy) == saved(b));
  Batch x, y;
  x.reserve(2, 1, 32);
  y.reserve(2, 1, 32);
  aidrl::nn::Rng r1(5), r2(5);
  b.sample(r1, 32, x);
  copy.sample(r2, 32, y);
  CHECK(x.obs == y.obs);
  CHECK(x.not_done == y.not_done);
}

TEST_CASE("replay buffer: a malformed saved buffer is refused as FORMAT", "[replay]") {
  ReplayBuffer b(2, 1, 8);
  for (int k = 0; k < 5; ++k) add_numbered(b, k);
  std::vector<uint8_t> bytes = saved(b);
  const auto refused = [](std::vector<uint8_t> data, Eigen::Index capacity, const char *words) {
    aidrl::learner_state::BlobReader r(data.data(), data.size());
    try {
      ReplayBuffer::read(r, 2, 1, capacity);
      FAIL("accepted");
    } catch (const aidrl::sdk::Error &e) {
      CHECK(e.code() == AIDRL_E_FORMAT);
      CHECK_THAT(e.what(), Catch::Contains(words));
    }
  };
  refused(bytes, 4, "holds 5 transitions, more than its capacity 4");
  refused(std::vector<uint8_t>(bytes.begin(), bytes.end() - 3), 8, "truncated");
  std::vector<uint8_t> bad_flag = bytes;
  const std::size_t last_flag = 3 * 8 + 5 * (2 + 1 + 1 + 2) * 4 + 4;  // counts, floats, 5th flag
  REQUIRE(bad_flag.size() == last_flag + 1);
  bad_flag[last_flag] = 2;
  refused(bad_flag, 8, "invalid termination flag");
  std::vector<uint8_t> bad_position = bytes;
  bad_position[8] = 3;  // next = 3 with 5 held and room for 8
  refused(bad_position, 8, "position is inconsistent");
}

TEST_CASE("polyak update: (1 - tau) target + tau source", "[replay]") {
  std::vector<float> target = {1.0f, -2.0f, 0.0f}, source = {3.0f, 2.0f, 1.0f};
  aidrl::offpolicy::polyak_update(target.data(), source.data(), 3, 0.25f);
  CHECK(target[0] == Approx(1.5f));
  CHECK(target[1] == Approx(-1.0f));
  CHECK(target[2] == Approx(0.25f));
}
