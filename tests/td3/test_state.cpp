// save_state / load_state: a resumed learner continues bit-identically (in
// both cadences, with a transition begun and not yet observed), and a bad
// blob is refused with its exact status while the learner stays unchanged.
#include <aidrl/sdk/error.hpp>

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "td3_test_support.hpp"

namespace {

using aidrl::td3::TrainFreq;
using namespace td3_test;

std::vector<uint8_t> save(const Td3Learner &l) {
  std::vector<uint8_t> blob(l.state_size());
  l.save_state(blob.data());
  return blob;
}

aidrl_status load_status(Td3Learner &l, const std::vector<uint8_t> &blob) {
  try {
    l.load_state(blob.data(), blob.size());
    return AIDRL_OK;
  } catch (const aidrl::sdk::Error &e) {
    return e.code();
  }
}

void check_resume(const Td3Config &c) {
  Td3Learner first(c, setup(true, 1));
  ToyEnv env;
  env.run(first, 60);
  first.update();
  env.run(first, 30);
  // Save between act and observe: the begun transition is part of the state.
  double a = 0;
  first.act(env.x, true, &a);
  const std::vector<uint8_t> blob = save(first);
  ToyEnv env2 = env;
  Td3Learner second(c, setup(true, 99));  // another seed: everything must come from the blob
  REQUIRE(load_status(second, blob) == AIDRL_OK);
  CHECK(save(second) == blob);
  const double next[2] = {0.1, 0.2};
  first.observe(-1.0, next, false, false);
  second.observe(-1.0, next, false, false);
  env.x[0] = env2.x[0] = 0.1;
  env.x[1] = env2.x[1] = 0.2;
  for (int round = 0; round < 3; ++round) {
    env.run(first, 40);
    env2.run(second, 40);
    const auto s1 = first.update(), s2 = second.update();
    for (std::size_t i = 0; i + 1 < s1.values.size(); ++i)
      CHECK(s1.values[i] == s2.values[i]);  // not update_ms
  }
  CHECK(first.gradient_steps_done() > 100);
  CHECK(save(first) == save(second));
}

}  // namespace

TEST_CASE("save/load: a resumed learner continues bit-identically", "[td3][state]") {
  Td3Config c = small_config();
  SECTION("train_freq update, gradient_steps -1") { check_resume(c); }
  SECTION("train_freq step, a replay buffer that wrapped around") {
    c.train_freq = TrainFreq::kStep;
    c.gradient_steps = 1;
    c.buffer_size = 50;
    check_resume(c);
  }
}

TEST_CASE("load_state refuses bad blobs with their status and changes nothing", "[td3][state]") {
  const Td3Config c = small_config();
  Td3Learner learner(c, setup(true));
  ToyEnv env;
  env.run(learner, 40);
  learner.update();
  const std::vector<uint8_t> good = save(learner);

  Td3Learner other(c, setup(true, 5));
  env.run(other, 20);
  const std::vector<uint8_t> before = save(other);

  std::vector<uint8_t> bad = good;
  bad[bad.size() / 2] ^= 1;
  CHECK(load_status(other, bad) == AIDRL_E_FORMAT);  // checksum
  bad = std::vector<uint8_t>(good.begin(), good.begin() + static_cast<long>(good.size() - 9));
  CHECK(load_status(other, bad) == AIDRL_E_FORMAT);  // truncated
  bad = good;
  bad[0] = 'X';
  CHECK(load_status(other, bad) == AIDRL_E_FORMAT);  // not a TD3 state
  bad = good;
  bad[8] = 9;
  CHECK(load_status(other, bad) == AIDRL_E_VERSION);

  Td3Config wider = c;
  wider.batch_size = 33;
  Td3Learner different(wider, setup(true, 5));
  const std::vector<uint8_t> different_before = save(different);
  CHECK(load_status(different, good) == AIDRL_E_INVALID_ARG);
  CHECK_THROWS_WITH(different.load_state(good.data(), good.size()),
                    Catch::Contains("other hyperparameters") && Catch::Contains("batch_size"));
  CHECK(save(different) == different_before);

  aidrl::td3::LearnerSetup three = setup(true, 5);
  three.n_obs = 3;
  Td3Learner sized(c, three);
  CHECK_THROWS_WITH(sized.load_state(good.data(), good.size()),
                    "the state was saved for 2 observations and 1 actions, this learner has 3 and 1");

  CHECK(save(other) == before);
  CHECK(load_status(other, good) == AIDRL_OK);
  CHECK(save(other) == good);
}
