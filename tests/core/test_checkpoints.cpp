// Checkpoints: a run interrupted (by max_updates or by a stop request) and
// resumed in a new session ends bit-identical to an uninterrupted run; a
// damaged checkpoint is a DataError that says so, never a crash or a
// silently wrong resume.
#include "trainer_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/trainer.hpp>

#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>

namespace fs = std::filesystem;
using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

const std::string kManifest = training_manifest(11, 4000, 1000);  // 4 updates, evaluation after each

struct RunResult {
  std::vector<uint8_t> learner_state;
  std::string evaluations, training;
};

RunResult read_run(Session &session, const std::string &out) {
  return {session.learner()->save(), read_text(out + "/evaluations.csv"), read_text(out + "/training.csv")};
}

RunResult uninterrupted_run(const TempDir &dir) {
  TrainingSetup setup(dir, kManifest);
  const std::string out = dir.file("straight");
  Trainer trainer(*setup.session, out);
  REQUIRE(trainer.run().completed);
  return read_run(*setup.session, out);
}

// Resumes the run in out from checkpoint in a new session and finishes it.
RunResult resume_and_finish(const TempDir &dir, const std::string &out, const std::string &checkpoint) {
  TrainingSetup setup(dir, kManifest);
  Trainer trainer(*setup.session, out);
  trainer.resume(checkpoint);
  CHECK(trainer.progress().updates == 2);
  CHECK(trainer.progress().steps == 2000);
  RecordingObserver obs;
  REQUIRE(trainer.run(&obs).completed);
  CHECK(obs.update_steps == std::vector<uint64_t>{3000, 4000});
  CHECK(obs.eval_steps == std::vector<uint64_t>{3000, 4000});  // no second evaluation at step 0
  CHECK(setup.log.messages(AIDRL_LOG_WARNING).empty());        // same settings as the checkpoint
  return read_run(*setup.session, out);
}

// A checkpoint of the run, interrupted after 2 of its 4 updates, in dir/name.
std::string checkpoint_after_two_updates(const TempDir &dir, const std::string &out) {
  TrainingSetup setup(dir, kManifest);
  Trainer trainer(*setup.session, out);
  const TrainOutcome part = trainer.run(nullptr, 2);
  REQUIRE_FALSE(part.completed);
  REQUIRE(part.progress.updates == 2);
  const std::string path = out + "/mid.ckpt";
  trainer.save_checkpoint(path);
  return path;
}

std::string with_crc(std::string body) {
  const uint32_t crc = crc32(body.data(), body.size());
  body.append(reinterpret_cast<const char *>(&crc), sizeof crc);
  return body;
}

void expect_resume_fails(const TempDir &dir, const std::string &path, const std::string &needle) {
  TrainingSetup setup(dir, kManifest);
  Trainer trainer(*setup.session, "");
  const std::vector<uint8_t> before = setup.session->learner()->save();
  try {
    trainer.resume(path);
    FAIL("resume accepted a damaged checkpoint");
  } catch (const DataError &e) {
    CHECK_THAT(e.what(), Contains(path) && Contains(needle));
  }
  // A refused checkpoint leaves the learner as it was.
  CHECK(setup.session->learner()->save() == before);
}

}  // namespace

TEST_CASE("a run interrupted after 2 of 4 updates and resumed is bit-identical to an uninterrupted run",
          "[checkpoint]") {
  TempDir dir;
  const RunResult straight = uninterrupted_run(dir);
  const std::string out = dir.file("resumed");
  const std::string mid = checkpoint_after_two_updates(dir, out);
  const RunResult resumed = resume_and_finish(dir, out, mid);
  CHECK(resumed.learner_state == straight.learner_state);
  CHECK(resumed.evaluations == straight.evaluations);
  CHECK(resumed.training == straight.training);
  CHECK(lines_of(resumed.evaluations).size() == 6);  // header + steps 0, 1000, ..., 4000
}

TEST_CASE("a stop request stops at an update boundary and the run resumes to the same end", "[checkpoint]") {
  TempDir dir;
  const RunResult straight = uninterrupted_run(dir);
  const std::string out = dir.file("stopped");
  StopFlag stop{false};
  {
    TrainingSetup setup(dir, kManifest, &stop);
    Trainer trainer(*setup.session, out);
    RecordingObserver obs;
    obs.stop_flag = &stop;
    obs.stop_after_updates = 2;
    const TrainOutcome outcome = trainer.run(&obs);
    CHECK(outcome.stopped);
    CHECK_FALSE(outcome.completed);
    CHECK(outcome.progress.updates == 2);
    CHECK(outcome.progress.steps == 2000);
    CHECK(outcome.final_checkpoint == out + "/interrupted.ckpt");
    CHECK(fs::is_regular_file(out + "/interrupted.ckpt"));
    CHECK_FALSE(fs::exists(out + "/final.ckpt"));
    CHECK(obs.update_steps == std::vector<uint64_t>{1000, 2000});
  }
  const RunResult resumed = resume_and_finish(dir, out, out + "/interrupted.ckpt");
  CHECK(resumed.learner_state == straight.learner_state);
  CHECK(resumed.evaluations == straight.evaluations);
  CHECK(resumed.training == straight.training);
}

TEST_CASE("load_learner_from_checkpoint restores the trained learner only", "[checkpoint]") {
  TempDir dir;
  const RunResult straight = uninterrupted_run(dir);
  TrainingSetup setup(dir, kManifest);
  load_learner_from_checkpoint(*setup.session, dir.file("straight") + "/final.ckpt");
  CHECK(setup.session->learner()->save() == straight.learner_state);
}

TEST_CASE("a damaged checkpoint is a DataError that says what is wrong", "[checkpoint]") {
  TempDir dir;
  const std::string out = dir.file("run");
  const std::string good_path = checkpoint_after_two_updates(dir, out);
  const std::string good = read_text(good_path);
  REQUIRE(good.size() > 64);
  const std::string bad = dir.file("bad.ckpt");

  SECTION("one flipped byte in the middle") {
    std::string data = good;
    data[data.size() / 2] = static_cast<char>(data[data.size() / 2] ^ 0x01);
    write_text(bad, data);
    expect_resume_fails(dir, bad, "checksum");
  }
  SECTION("one flipped byte in the stored checksum") {
    std::string data = good;
    data.back() = static_cast<char>(data.back() ^ 0x80);
    write_text(bad, data);
    expect_resume_fails(dir, bad, "corrupt");
  }
  SECTION("another checkpoint format version") {
    std::string data = good;
    const uint32_t version = 2;
    std::memcpy(&data[8], &version, sizeof version);  // after the 8-byte magic
    write_text(bad, with_crc(data.substr(0, data.size() - 4)));
    expect_resume_fails(dir, bad, "format version 2");
  }
  SECTION("a truncated file") {
    write_text(bad, good.substr(0, good.size() / 2));
    expect_resume_fails(dir, bad, "corrupt");
    write_text(bad, good.substr(0, 10));
    expect_resume_fails(dir, bad, "not an aidrl checkpoint");
    write_text(bad, "");
    expect_resume_fails(dir, bad, "not an aidrl checkpoint");
  }
  SECTION("a truncated payload behind a valid checksum") {
    write_text(bad, with_crc(good.substr(0, good.size() - 4 - 100)));
    expect_resume_fails(dir, bad, "truncated");
  }
  SECTION("a learner state of another version inside a valid checkpoint") {
    std::string body = good.substr(0, good.size() - 4);
    // The learner blob is the last field: its magic right after its u64 length.
    std::size_t blob = std::string::npos;
    for (auto p = body.find("TLRN"); p != std::string::npos && p >= 8; p = body.find("TLRN", p + 1)) {
      uint64_t len = 0;
      std::memcpy(&len, &body[p - 8], sizeof len);
      if (len == body.size() - p) blob = p;
    }
    REQUIRE(blob != std::string::npos);
    const uint32_t version = 9;
    std::memcpy(&body[blob + 4], &version, sizeof version);
    write_text(bad, with_crc(body));
    expect_resume_fails(dir, bad, "state format version 9");
  }
  SECTION("not a checkpoint at all") {
    write_text(bad, "[plant]\nplugin = \"double_tank\"\n");
    expect_resume_fails(dir, bad, "not an aidrl checkpoint");
  }
}

TEST_CASE("resuming from a checkpoint that does not exist is an IoError naming it", "[checkpoint]") {
  TempDir dir;
  TrainingSetup setup(dir, kManifest);
  Trainer trainer(*setup.session, "");
  REQUIRE_THROWS_AS(trainer.resume(dir.file("none.ckpt")), IoError);
  REQUIRE_THROWS_WITH(trainer.resume(dir.file("none.ckpt")), Contains("none.ckpt") && Contains("no such file"));
}

TEST_CASE("resuming under other settings warns but continues", "[checkpoint]") {
  TempDir dir;
  const std::string out = dir.file("run");
  const std::string mid = checkpoint_after_two_updates(dir, out);
  TrainingSetup setup(dir, training_manifest(11, 4000, 1000, 5, "noise_std = 0.2\n"));
  Trainer trainer(*setup.session, "");
  trainer.resume(mid);
  const auto warnings = setup.log.messages(AIDRL_LOG_WARNING);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Contains("other settings"));
}

TEST_CASE("resuming a finished run reports the figures of its last evaluation", "[checkpoint]") {
  TempDir dir;
  uninterrupted_run(dir);
  const std::string out = dir.file("straight");
  const auto last_row = lines_of(read_text(out + "/evaluations.csv")).back();  // "4000,4,<mean_return>,..."
  TrainingSetup setup(dir, kManifest);
  Trainer trainer(*setup.session, "");
  trainer.resume(out + "/final.ckpt");
  const TrainOutcome outcome = trainer.run();
  CHECK(outcome.completed);
  CHECK(outcome.progress.updates == 4);
  // What `aidrl train --resume` prints for a finished run: not an empty result.
  REQUIRE(outcome.progress.has_eval);
  REQUIRE(outcome.progress.last_eval.returns.size() == 5);
  CHECK(last_row.rfind("4000,4," + csv_number(outcome.progress.last_eval.return_spread.mean) + ",", 0) == 0);
}

TEST_CASE("a learner refuses a damaged or foreign state blob and keeps its own", "[checkpoint]") {
  TempDir dir;
  TrainingSetup setup(dir, kManifest);
  Trainer(*setup.session, "").run(nullptr, 1);
  Learner &learner = *setup.session->learner();
  const std::vector<uint8_t> good = learner.save();
  REQUIRE(good.size() > 16);
  auto expect_refused = [&](std::vector<uint8_t> blob, aidrl_status status, const std::string &needle) {
    try {
      learner.load(blob);
      FAIL("load accepted a bad blob");
    } catch (const PluginCallError &e) {
      CHECK(e.status() == status);
      CHECK_THAT(e.what(), Contains("learner 'test_learner': load_state failed") && Contains(needle));
    }
    CHECK(learner.save() == good);
  };
  std::vector<uint8_t> flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  expect_refused(flipped, AIDRL_E_FORMAT, "checksum");
  std::vector<uint8_t> version = good;
  version[4] = 7;
  expect_refused(version, AIDRL_E_VERSION, "version 7");
  expect_refused({}, AIDRL_E_FORMAT, "bad magic");
  expect_refused(std::vector<uint8_t>(good.begin(), good.begin() + 12), AIDRL_E_FORMAT, "");
  // The good blob loads back into another instance, which then saves the same bytes.
  TrainingSetup other(dir, kManifest);
  other.session->learner()->load(good);
  CHECK(other.session->learner()->save() == good);
}
