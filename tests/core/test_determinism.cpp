// All randomness comes from seeds: the same manifest and seed give the same
// run bit for bit; another seed gives other training data.
#include "trainer_support.hpp"

#include <aidrl/core/trainer.hpp>

#include <catch2/catch.hpp>

using namespace aidrl;
using namespace aidrl_test;

namespace {

struct RunOutput {
  std::string evaluations, training;
  std::vector<uint8_t> learner_state;
};

RunOutput train(uint64_t seed, const std::string &name) {
  TempDir dir;
  TrainingSetup setup(dir, training_manifest(seed, 2000, 1000));
  const std::string out = dir.file(name);
  Trainer trainer(*setup.session, out);
  REQUIRE(trainer.run().completed);
  return {read_text(out + "/evaluations.csv"), read_text(out + "/training.csv"),
          setup.session->learner()->save()};
}

EvalResult evaluate_noisy_plant(uint64_t eval_seed) {
  TempDir dir;
  write_small_eval_set(dir.path());
  CapturingLogger log;
  Session s(parse_manifest("[plant]\nplugin = \"double_tank\"\nprocess_noise_std = 0.05\n\n"
                           "[prior]\nplugin = \"p_controller\"\n\n"
                           "[evaluation]\nepisodes = \"eval5.csv\"\nseed = " +
                               std::to_string(eval_seed) + "\n",
                           dir.path()),
            fixture_options(&log));
  return s.evaluate();
}

}  // namespace

TEST_CASE("the same manifest and seed evaluate bit-identically", "[determinism]") {
  CapturingLogger log;
  SessionOptions options;
  options.logger = &log;
  const std::string path = source_dir() + "/examples/p_prior.toml";
  Session a(Manifest::load(path), options), b(Manifest::load(path), options);
  const EvalResult ra = a.evaluate(), rb = b.evaluate();
  CHECK(ra.returns == rb.returns);  // exact, not approximate
  CHECK(ra.mean_abs_errors == rb.mean_abs_errors);
  CHECK(a.evaluate().returns == ra.returns);  // and again in the same session
}

TEST_CASE("plant noise follows the evaluation seed", "[determinism]") {
  const EvalResult a = evaluate_noisy_plant(3), b = evaluate_noisy_plant(3), c = evaluate_noisy_plant(4);
  CHECK(a.returns == b.returns);
  CHECK(a.returns != c.returns);
}

TEST_CASE("the same training seed gives identical logs and learner state", "[determinism]") {
  const RunOutput a = train(5, "a"), b = train(5, "b");
  CHECK(a.evaluations == b.evaluations);
  CHECK(a.training == b.training);
  CHECK(a.learner_state == b.learner_state);
}

TEST_CASE("another training seed gives other training data", "[determinism]") {
  const RunOutput a = train(5, "a"), c = train(6, "c");
  CHECK(a.training != c.training);  // mean rewards of other set points and noise
  CHECK(a.learner_state != c.learner_state);
  // The evaluation episodes are fixed; only the learner trained on them differs.
  CHECK(lines_of(a.evaluations)[1] == lines_of(c.evaluations)[1]);  // step 0: the untrained learner
}
