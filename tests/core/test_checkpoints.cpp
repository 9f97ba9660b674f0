// Checkpoints: a run interrupted (by max_updates or by a stop request) and
// resumed in a new session ends bit-identical to an uninterrupted run; a
// damaged checkpoint is a DataError that says so, never a crash or a
// silently wrong resume.
#include "trainer_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/trainer.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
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

// The fields of a format-2 checkpoint in file order, so a test can damage
// or drop one behind a valid checksum.
enum Field {
  kLearnerName,
  kManifestText,
  kSteps,
  kUpdates,
  kTrainSeconds,
  kNextEval,
  kNextCheckpoint,
  kGenerator,
  kTrainingLog,
  kEvalLog,
  kLearnerState,
  kRecordFirst  // the setup record (format 2): 8 more fields
};
constexpr std::size_t kFieldWidth[] = {0, 0, 8, 8, 8, 8, 8, 0, 0, 0, 0, 0, 0, 0, 0, 4, 4, 8, 0};  // 0: string

struct CheckpointParts {
  std::string head;                 // magic and format version
  std::vector<std::string> fields;  // raw bytes, strings with their length
};

CheckpointParts split_checkpoint(const std::string &file) {
  CheckpointParts parts{file.substr(0, 12), {}};
  std::size_t pos = 12;
  const std::size_t end = file.size() - 4;  // the checksum
  for (std::size_t width : kFieldWidth) {
    REQUIRE(pos < end);
    std::size_t n = width;
    if (n == 0) {
      uint64_t len = 0;
      std::memcpy(&len, &file[pos], sizeof len);
      n = 8 + len;
    }
    parts.fields.push_back(file.substr(pos, n));
    pos += n;
  }
  REQUIRE(pos == end);
  return parts;
}

std::string join_checkpoint(const CheckpointParts &parts) {
  std::string body = parts.head;
  for (const std::string &f : parts.fields) body += f;
  return with_crc(body);
}

std::string string_field(const std::string &text) {
  const uint64_t len = text.size();
  return std::string(reinterpret_cast<const char *>(&len), sizeof len) + text;
}

// The same checkpoint as format version 1 wrote it: no setup record.
std::string as_version_1(const std::string &file) {
  CheckpointParts parts = split_checkpoint(file);
  parts.fields.resize(kRecordFirst);
  const uint32_t version = 1;
  std::memcpy(&parts.head[8], &version, sizeof version);
  return join_checkpoint(parts);
}

// kManifest without its prior: a plain learner.
std::string without_prior(const std::string &manifest) {
  const std::string prior = "[prior]\nplugin = \"p_controller\"\n\n";
  const std::size_t at = manifest.find(prior);
  REQUIRE(at != std::string::npos);
  return manifest.substr(0, at) + manifest.substr(at + prior.size());
}

// The final checkpoint of an uninterrupted run of manifest in dir/name.
std::string trained_checkpoint(const TempDir &dir, const std::string &manifest, const std::string &name) {
  TrainingSetup setup(dir, manifest);
  Trainer trainer(*setup.session, dir.file(name));
  REQUIRE(trainer.run().completed);
  return dir.file(name) + "/final.ckpt";
}

// The DataError message of loading path into a session of manifest, for
// evaluation and for resuming; both must refuse it and keep the learner.
std::vector<std::string> refusals(const TempDir &dir, const std::string &manifest, const std::string &path) {
  std::vector<std::string> messages;
  TrainingSetup setup(dir, manifest);
  const std::vector<uint8_t> before = setup.session->learner()->save();
  try {
    load_learner_from_checkpoint(*setup.session, path);
    FAIL("evaluate accepted the checkpoint");
  } catch (const DataError &e) {
    messages.push_back(e.what());
  }
  Trainer trainer(*setup.session, "");
  try {
    trainer.resume(path);
    FAIL("resume accepted the checkpoint");
  } catch (const DataError &e) {
    messages.push_back(e.what());
  }
  CHECK(setup.session->learner()->save() == before);
  CHECK(trainer.progress().steps == 0);
  return messages;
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
    const uint32_t version = 3;
    std::memcpy(&data[8], &version, sizeof version);  // after the 8-byte magic
    write_text(bad, with_crc(data.substr(0, data.size() - 4)));
    expect_resume_fails(dir, bad, "format version 3, this aidrl reads 1 to 2");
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
    CheckpointParts parts = split_checkpoint(good);
    std::string &blob = parts.fields[kLearnerState];
    REQUIRE(blob.substr(8, 4) == "TLRN");  // after its u64 length
    const uint32_t version = 9;
    std::memcpy(&blob[8 + 4], &version, sizeof version);
    write_text(bad, join_checkpoint(parts));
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
  REQUIRE_THROWS_WITH(trainer.resume(dir.file("none.ckpt")),
                      Contains("none.ckpt") && Contains("no such file"));
}

TEST_CASE(
    "resuming under other settings is an error naming the first difference, --force warns and continues",
    "[checkpoint]") {
  TempDir dir;
  const std::string out = dir.file("run");
  const std::string mid = checkpoint_after_two_updates(dir, out);
  std::string other = kManifest;
  other.replace(other.find("eval_every = 1000"), 17, "eval_every = 500");
  {
    TrainingSetup setup(dir, other);
    const std::string run_manifest = read_text(out + "/manifest.toml");
    Trainer trainer(*setup.session, out);
    REQUIRE_THROWS_AS(trainer.resume(mid), DataError);
    // The run folder's manifest, the one to resume with, is left alone.
    CHECK(read_text(out + "/manifest.toml") == run_manifest);
    REQUIRE_THROWS_WITH(trainer.resume(mid),
                        Contains("'" + mid +
                                 "' was written by a run with other settings ([training] eval_every = "
                                 "1000 there, [training] eval_every = 500 here)") &&
                            Contains("--force"));
    CHECK(trainer.progress().steps == 0);
  }
  TrainingSetup setup(dir, other);
  Trainer trainer(*setup.session, "");
  trainer.resume(mid, ResumeMode::Force);
  CHECK(trainer.progress().steps == 2000);
  const auto warnings = setup.log.messages(AIDRL_LOG_WARNING);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0],
             Contains("eval_every = 1000 there") && Contains("continuing with the current manifest"));
}

TEST_CASE("a higher total_steps is not other settings: a finished run trains on", "[checkpoint]") {
  TempDir dir;
  const std::string final_ckpt = trained_checkpoint(dir, kManifest, "run");
  TrainingSetup setup(dir, training_manifest(11, 6000, 1000));
  Trainer trainer(*setup.session, "");
  trainer.resume(final_ckpt);
  CHECK(setup.log.messages(AIDRL_LOG_WARNING).empty());
  CHECK(trainer.run().progress.updates == 6);
}

TEST_CASE(
    "a plain learner's checkpoint is refused by a residual manifest and the reverse, naming the difference",
    "[checkpoint]") {
  TempDir dir;
  const std::string plain = without_prior(kManifest);
  SECTION("plain checkpoint, residual manifest") {
    const std::string path = trained_checkpoint(dir, plain, "plain");
    for (const std::string &m : refusals(dir, kManifest, path))
      CHECK_THAT(m, Contains("checkpoint '" + path +
                             "' was written for a plain 'test_learner' learner (no prior); "
                             "this manifest has prior 'p_controller' (residual)"));
  }
  SECTION("residual checkpoint, plain manifest") {
    const std::string path = trained_checkpoint(dir, kManifest, "residual");
    for (const std::string &m : refusals(dir, plain, path))
      CHECK_THAT(m, Contains("checkpoint '" + path +
                             "' was written for a residual 'test_learner' learner on prior "
                             "'p_controller'; this manifest has no prior (plain)"));
  }
  SECTION("--force resumes anyway and warns with the difference") {
    const std::string path = trained_checkpoint(dir, plain, "plain");
    TrainingSetup setup(dir, kManifest);
    Trainer trainer(*setup.session, "");
    trainer.resume(path, ResumeMode::Force);
    CHECK(trainer.progress().steps == 4000);
    bool named = false;
    for (const std::string &w : setup.log.messages(AIDRL_LOG_WARNING))
      named = named ||
              (w.find("(no prior); this manifest has prior 'p_controller' (residual)") != std::string::npos &&
               w.find("--force") != std::string::npos);
    CHECK(named);
  }
}

TEST_CASE("a checkpoint of other sizes or another observation or action map is refused, naming the value",
          "[checkpoint]") {
  TempDir dir;
  const std::string path = trained_checkpoint(dir, kManifest, "run");
  SECTION("the integrated error in the observation: 3 observations then, 4 now") {
    std::string m = kManifest;
    m.replace(m.find("[task]\n"), 7, "[task]\nintegral_error = true\n");
    for (const std::string &msg : refusals(dir, m, path))
      CHECK_THAT(msg, Contains("'" + path +
                               "' was written for observation size 3 and action size 1; this manifest "
                               "gives 4 and 1"));
  }
  SECTION("another action scale") {
    std::string m = kManifest;
    m.replace(m.find("[task]\n"), 7, "[task]\naction_scale = 2.5\n");
    for (const std::string &msg : refusals(dir, m, path))
      CHECK_THAT(msg,
                 Contains("was written with other learner settings ([task] action_scale = 5 there, [task] "
                          "action_scale = 2.5 here)"));
  }
  SECTION("another value in [learner]") {
    for (const std::string &msg :
         refusals(dir, training_manifest(11, 4000, 1000, 5, "noise_std = 0.2\n"), path))
      CHECK_THAT(msg, Contains("other learner settings ([learner] noise_std = ") &&
                          Contains("noise_std = 0.2 here"));
  }
}

TEST_CASE("a format-1 checkpoint still loads, with a warning, its prior is still checked", "[checkpoint]") {
  TempDir dir;
  const std::string v1 = dir.file("v1.ckpt");
  write_text(v1, as_version_1(read_text(trained_checkpoint(dir, kManifest, "run"))));
  {
    TrainingSetup setup(dir, kManifest);
    load_learner_from_checkpoint(*setup.session, v1);
    const auto warnings = setup.log.messages(AIDRL_LOG_WARNING);
    REQUIRE(warnings.size() == 1);
    CHECK_THAT(warnings[0], Contains("'" + v1 + "' has format version 1, which records no learner setup"));
    Trainer trainer(*setup.session, "");
    trainer.resume(v1);
    CHECK(trainer.progress().steps == 4000);
  }
  for (const std::string &m : refusals(dir, without_prior(kManifest), v1))
    CHECK_THAT(
        m,
        Contains("was written for a residual 'test_learner' learner on prior 'p_controller'; this manifest "
                 "has no prior (plain)"));
}

TEST_CASE("a refused resume leaves the session as it was: it evaluates the same and trains as if fresh",
          "[checkpoint]") {
  TempDir dir;
  const RunResult straight = uninterrupted_run(dir);
  const std::string out = dir.file("run");
  const std::string mid = checkpoint_after_two_updates(dir, out);
  // A generator state that does not parse, behind a valid checksum: the
  // learner state before it is good and would load.
  CheckpointParts parts = split_checkpoint(read_text(mid));
  parts.fields[kGenerator] = string_field("not a generator state");
  const std::string bad = dir.file("bad_generator.ckpt");
  write_text(bad, join_checkpoint(parts));

  TrainingSetup setup(dir, kManifest);
  Trainer trainer(*setup.session, dir.file("fresh"));
  const EvalResult before = setup.session->evaluate();
  const std::vector<uint8_t> learner_before = setup.session->learner()->save();
  REQUIRE_THROWS_AS(trainer.resume(bad), DataError);
  REQUIRE_THROWS_WITH(trainer.resume(bad), Contains("'" + bad + "' is corrupt (generator state)"));
  CHECK(setup.session->learner()->save() == learner_before);
  CHECK(trainer.progress().steps == 0);
  CHECK(trainer.progress().updates == 0);
  const EvalResult after = setup.session->evaluate();
  CHECK(after.return_spread.mean == before.return_spread.mean);
  CHECK(after.returns == before.returns);
  // And it trains as a fresh run: all four updates, evaluated as the
  // uninterrupted run was (its logs count the extra evaluations' acts).
  const TrainOutcome outcome = trainer.run();
  REQUIRE(outcome.completed);
  CHECK(outcome.progress.updates == 4);
  CHECK(read_text(dir.file("fresh") + "/evaluations.csv") == straight.evaluations);
}

TEST_CASE("a damaged log or count behind a valid checksum is refused before anything changes",
          "[checkpoint]") {
  TempDir dir;
  const std::string mid = checkpoint_after_two_updates(dir, dir.file("run"));
  const std::string bad = dir.file("bad.ckpt");
  SECTION("an evaluation log without its header") {
    CheckpointParts parts = split_checkpoint(read_text(mid));
    parts.fields[kEvalLog] = string_field("1000,1,-3,0,1,0\n");
    write_text(bad, join_checkpoint(parts));
    expect_resume_fails(dir, bad, "corrupt (evaluation log)");
  }
  SECTION("a training log cut mid-line") {
    CheckpointParts parts = split_checkpoint(read_text(mid));
    const std::string log = parts.fields[kTrainingLog].substr(8);
    parts.fields[kTrainingLog] = string_field(log.substr(0, log.size() - 3));
    write_text(bad, join_checkpoint(parts));
    expect_resume_fails(dir, bad, "corrupt (training log)");
  }
  SECTION("more updates than steps") {
    CheckpointParts parts = split_checkpoint(read_text(mid));
    const uint64_t updates = 5000;
    parts.fields[kUpdates].assign(reinterpret_cast<const char *>(&updates), sizeof updates);
    write_text(bad, join_checkpoint(parts));
    expect_resume_fails(dir, bad, "corrupt (5000 updates in 2000 steps)");
  }
  SECTION("a setup record that does not match its hash") {
    CheckpointParts parts = split_checkpoint(read_text(mid));
    std::string &meaning = parts.fields.back();
    meaning.back() = meaning.back() == 'x' ? 'y' : 'x';
    write_text(bad, join_checkpoint(parts));
    expect_resume_fails(dir, bad, "corrupt (setup record)");
  }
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

namespace {

// The files of a run folder's checkpoints/ and the run folder's own .ckpt.
std::vector<std::string> checkpoint_files(const std::string &out) {
  std::vector<std::string> names;
  for (const auto &e : fs::directory_iterator(out + "/checkpoints"))
    names.push_back("checkpoints/" + e.path().filename().string());
  for (const auto &e : fs::directory_iterator(out))
    if (e.path().extension() == ".ckpt") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// kManifest with a checkpoint every 2000 steps (every other update).
std::string every_2000() {
  std::string m = kManifest;
  m.replace(m.find("eval_every = 1000\n"), 18, "eval_every = 1000\ncheckpoint_every = 2000\n");
  return m;
}

}  // namespace

TEST_CASE("an interrupted and resumed run ends with exactly the checkpoint files of an uninterrupted one",
          "[checkpoint]") {
  TempDir dir;
  const std::string straight = dir.file("straight");
  {
    TrainingSetup setup(dir, every_2000());
    REQUIRE(Trainer(*setup.session, straight).run().completed);
  }
  const std::vector<std::string> want{"checkpoints/step_0000002000.ckpt", "checkpoints/step_0000004000.ckpt",
                                      "final.ckpt"};
  REQUIRE(checkpoint_files(straight) == want);
  auto finish = [&](const std::string &out) {
    TrainingSetup setup(dir, every_2000());
    Trainer trainer(*setup.session, out);
    trainer.resume(find_latest_checkpoint(out));
    REQUIRE(trainer.run().completed);
    CHECK(read_text(out + "/training.csv") == read_text(straight + "/training.csv"));
  };
  SECTION("cut off (as by kill -9) after the scheduled checkpoint at 2000") {
    const std::string out = dir.file("cut");
    {
      TrainingSetup setup(dir, every_2000());
      REQUIRE(Trainer(*setup.session, out).run(nullptr, 2).progress.steps == 2000);
    }
    REQUIRE(find_latest_checkpoint(out) == out + "/checkpoints/step_0000002000.ckpt");
    finish(out);
    CHECK(checkpoint_files(out) == want);
  }
  SECTION("stopped off the schedule, at 3000") {
    const std::string out = dir.file("stopped");
    StopFlag stop{false};
    {
      TrainingSetup setup(dir, every_2000(), &stop);
      RecordingObserver obs;
      obs.stop_flag = &stop;
      obs.stop_after_updates = 3;
      const TrainOutcome outcome = Trainer(*setup.session, out).run(&obs);
      REQUIRE(outcome.stopped);
      CHECK(obs.checkpoints ==
            std::vector<std::string>{out + "/checkpoints/step_0000002000.ckpt", out + "/interrupted.ckpt"});
    }
    REQUIRE(find_latest_checkpoint(out) == out + "/interrupted.ckpt");
    finish(out);
    CHECK(checkpoint_files(out) == want);  // interrupted.ckpt is gone once the run is finished
  }
}

TEST_CASE("find_latest_checkpoint prefers a step file with more steps than interrupted.ckpt",
          "[checkpoint]") {
  TempDir dir;
  const std::string out = dir.file("run");
  TrainingSetup setup(dir, every_2000());
  Trainer trainer(*setup.session, out);
  REQUIRE(trainer.run(nullptr, 1).progress.steps == 1000);
  trainer.save_checkpoint(out + "/interrupted.ckpt");       // a stop at 1000, resumed ...
  REQUIRE(trainer.run(nullptr, 1).progress.steps == 2000);  // ... and cut off after the step file at 2000
  CHECK(find_latest_checkpoint(out) == out + "/checkpoints/step_0000002000.ckpt");
}

TEST_CASE("PPO: a resumed run's training.csv is bit-identical to an uninterrupted run's (update_ms aside)",
          "[checkpoint][ppo]") {
  // PPO's statistics, explained_variance among them, once depended on where
  // the learner's buffers lay in memory; the wall-clock update_ms differs
  // by nature and is cut off.
  std::string manifest = kManifest;
  manifest.replace(manifest.find("plugin = \"test_learner\"\nexpected_episode_steps = 200\n"), 53,
                   "plugin = \"ppo\"\nhidden_sizes = [16, 16]\nepochs = 2\n");
  auto without_update_ms = [](const std::string &csv) {
    std::string out;
    for (const std::string &line : lines_of(csv)) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  };
  TempDir dir;
  const std::string straight = dir.file("straight"), resumed = dir.file("resumed");
  {
    TrainingSetup setup(dir, manifest);
    REQUIRE(Trainer(*setup.session, straight).run().completed);
  }
  {
    TrainingSetup setup(dir, manifest);
    REQUIRE(Trainer(*setup.session, resumed).run(nullptr, 2).progress.updates == 2);
  }
  std::vector<std::vector<char>> ballast;  // other allocations before the resumed learner's
  for (int i = 1; i < 40; ++i) ballast.emplace_back(static_cast<std::size_t>(i * 24));
  TrainingSetup setup(dir, manifest);
  Trainer trainer(*setup.session, resumed);
  trainer.resume(find_latest_checkpoint(resumed));
  REQUIRE(trainer.run().completed);
  const std::string want = read_text(straight + "/training.csv"), got = read_text(resumed + "/training.csv");
  REQUIRE(lines_of(want).front().substr(lines_of(want).front().rfind(',')) == ",update_ms");
  CHECK(without_update_ms(got) == without_update_ms(want));
  CHECK(read_text(resumed + "/evaluations.csv") == read_text(straight + "/evaluations.csv"));
}
