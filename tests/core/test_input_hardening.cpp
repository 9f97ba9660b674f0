// Input hardening: what a user (or anyone who can write a manifest, a CSV or
// a path) hands aidrl is refused with a clear error rather than hanging it,
// bending a figure, or reaching the terminal raw:
// - a FIFO, a device or a folder given as a manifest, an evaluation set or a
//   checkpoint is refused at once (a FIFO without a writer once blocked the
//   open forever, /dev/zero was read until memory ran out);
// - a NUL byte in a manifest or a CSV is an error at its line and column (it
//   once cut "1<NUL>9" to 1, silently);
// - set points and initial states outside what the plant admits (its nominal
//   range widened by its width on each side) are errors with file:line;
// - user strings in messages are escaped (no raw ESC byte) and cut;
// - a command-line override does not hide an invalid manifest value.
// The tests that could hang on a regression are bounded: a watchdog opens a
// FIFO for writing, which ends a blocked open, and the CLI runs under
// timeout(1), so a regression fails instead of stopping the suite.
#include "test_support.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/session.hpp>

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <thread>

using namespace aidrl;
using namespace aidrl_test;
using Catch::Contains;

namespace {

const char kEscape = '\x1b';

// Ends every open() of a FIFO that blocks waiting for a writer: after
// kPatience without cancel(), it keeps opening the FIFO for writing (which
// lets a blocked reader's open return, to read end-of-file) and closing it
// again until cancelled. fired() tells whether the code under test blocked.
class FifoWatchdog {
 public:
  explicit FifoWatchdog(std::string fifo) : fifo_(std::move(fifo)), thread_([this] { run(); }) {}
  ~FifoWatchdog() {
    cancel();
    thread_.join();
  }
  void cancel() {
    std::lock_guard<std::mutex> lock(mutex_);
    cancelled_ = true;
    wake_.notify_all();
  }
  bool fired() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return fired_;
  }

 private:
  static constexpr std::chrono::seconds kPatience{15};

  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (wake_.wait_for(lock, kPatience, [this] { return cancelled_; })) return;
    fired_ = true;
    // O_NONBLOCK: fails (ENXIO) while no reader is blocked in open(), and
    // succeeds once one is.
    while (!cancelled_) {
      const int fd = ::open(fifo_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
      if (fd >= 0) ::close(fd);
      wake_.wait_for(lock, std::chrono::milliseconds(20));
    }
  }

  const std::string fifo_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool cancelled_ = false, fired_ = false;
  std::thread thread_;
};

std::string make_fifo(const TempDir &dir, const std::string &name) {
  const std::string path = dir.file(name);
  REQUIRE(::mkfifo(path.c_str(), 0600) == 0);
  return path;
}

// The message of the exception fn throws, checked to be of class E.
template <class E, class Fn>
std::string message_of(Fn fn) {
  try {
    fn();
  } catch (const E &e) {
    return e.what();
  }
  FAIL("expected an exception of the class under test");
  return {};
}

// Opens a session over text (as test.toml in dir) with the fixtures on the path.
void open_session(const std::string &text, const std::string &dir = ".") {
  CapturingLogger log;
  Session s(parse_manifest(text, dir), fixture_options(&log));
}

// The message of whatever error opening a session over text raises.
std::string session_error(const std::string &text, const std::string &dir = ".") {
  return message_of<Error>([&] { open_session(text, dir); });
}

// The double tank with the P prior, evaluated on episodes (a path).
std::string tank_manifest(const std::string &episodes) {
  return "[plant]\nplugin = \"double_tank\"\n\n[prior]\nplugin = \"p_controller\"\n\n[evaluation]\nepisodes = \"" +
         episodes + "\"\n";
}

// The evaluation set of a session over tank_manifest(csv_path).
std::string eval_set_error(const TempDir &dir, const std::string &csv_path) {
  CapturingLogger log;
  Session s(parse_manifest(tank_manifest(csv_path), dir.path()), fixture_options(&log));
  return message_of<DataError>([&] { s.eval_episodes(); });
}

constexpr const char *kTankHeader = "episode,setpoint_cm,x1_0_cm,x2_0_cm\n";

// Runs `aidrl args` in folder cwd, stderr merged, bounded by timeout(1) (exit
// status 124 when it hung) and, outside AddressSanitizer builds (whose
// shadow memory needs a huge address space), by a 4 GiB address-space limit,
// so that reading /dev/zero forever fails instead of exhausting the machine.
CommandResult run_cli(const std::string &args, const std::string &cwd) {
#if defined(__SANITIZE_ADDRESS__)
  const std::string limit;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  const std::string limit;
#else
  const std::string limit = "ulimit -v 4194304; ";
#endif
#else
  const std::string limit = "ulimit -v 4194304; ";
#endif
  return run_command("cd " + shell_quote(cwd) + " && (" + limit + "exec timeout -k 5 60 " +
                         shell_quote(cli_path()) + " " + args + ")",
                     true);
}

// The line number of the first line of text that contains what.
int line_of(const std::string &text, const std::string &what) {
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].find(what) != std::string::npos) return static_cast<int>(i + 1);
  FAIL("no line holds " + what);
  return 0;
}

bool has_escape_byte(const std::string &s) { return s.find(kEscape) != std::string::npos; }

}  // namespace

// ------------------------------------------------------------ quoting

TEST_CASE("printable() escapes what a terminal would act on and keeps UTF-8 text", "[input][quote]") {
  CHECK(printable("double_tank") == "double_tank");
  CHECK(printable("\x1b[31mred\x1b[0m") == "\\x1B[31mred\\x1B[0m");
  CHECK(printable("a\tb\nc\rd\x7f\x07") == "a\\tb\\nc\\rd\\x7F\\x07");
  CHECK(printable(std::string("nul\0here", 8)) == "nul\\x00here");
  CHECK(printable("back\\slash") == "back\\\\slash");
  CHECK(printable("caf\xc3\xa9 10 \xe2\x82\xac \xf0\x9f\x92\xa7") ==
        "caf\xc3\xa9 10 \xe2\x82\xac \xf0\x9f\x92\xa7");
  // C1 controls (the 8-bit CSI) and bidirectional overrides act invisibly.
  CHECK(printable("\xc2\x9b"
                  "2J") == "\\u009B2J");
  CHECK(printable("\xe2\x80\xae"
                  "gpj.exe") == "\\u202Egpj.exe");
  CHECK(printable("\xe2\x81\xa6x") == "\\u2066x");
  // Not UTF-8: a stray byte, an overlong '/', a cut sequence, a surrogate.
  CHECK(printable("\xff\xfe") == "\\xFF\\xFE");
  CHECK(printable("\xc0\xaf") == "\\xC0\\xAF");
  CHECK(printable("\xe2\x82") == "\\xE2\\x82");
  CHECK(printable("\xed\xa0\x80") == "\\xED\\xA0\\x80");
  CHECK(printable("\xf4\x90\x80\x80") == "\\xF4\\x90\\x80\\x80");
  CHECK(quoted("it's") == "'it\\'s'");
  CHECK(printable("it's") == "it's");
}

TEST_CASE("printable() cuts long text after whole characters and says how long it was", "[input][quote]") {
  CHECK(printable(std::string(200, 'a')) == std::string(80, 'a') + "... (200 bytes)");
  CHECK(printable(std::string(80, 'a')) == std::string(80, 'a'));
  // An escape or a UTF-8 character is never split.
  CHECK(printable(std::string(79, 'a') + "\x1b") == std::string(79, 'a') + "... (80 bytes)");
  CHECK(printable(std::string(79, 'a') + "\xc3\xa9") == std::string(79, 'a') + "... (81 bytes)");
  CHECK(printable(std::string(20, 'a'), 10) == std::string(10, 'a') + "... (20 bytes)");
  CHECK(quoted(std::string(100, 'b')) == "'" + std::string(80, 'b') + "'... (100 bytes)");
  const std::string escapes(300, kEscape);
  CHECK(printable(escapes).size() <= kQuoteMaxBytes + std::string("... (300 bytes)").size());
}

// ------------------------------------------------------------ files that are not regular files

TEST_CASE("read_file refuses a FIFO, a device and a folder at once, and a file over its bound",
          "[input][io]") {
  TempDir dir;
  SECTION("a FIFO without a writer") {
    const std::string fifo = make_fifo(dir, "pipe");
    FifoWatchdog watchdog(fifo);
    const std::string m = message_of<IoError>([&] { read_file(fifo); });
    watchdog.cancel();
    CHECK_FALSE(watchdog.fired());
    CHECK_THAT(m, Contains("cannot read '" + fifo + "'") && Contains("is a FIFO, not a regular file"));
  }
  SECTION("a character device") {
    CHECK_THAT(message_of<IoError>([] { read_file("/dev/null"); }),
               Contains("'/dev/null'") && Contains("is a character device, not a regular file"));
  }
  SECTION("a folder") {
    CHECK_THAT(message_of<IoError>([&] { read_file(dir.path()); }),
               Contains("is a directory, not a regular file"));
  }
  SECTION("a missing file") {
    CHECK_THAT(message_of<IoError>([&] { read_file(dir.file("absent")); }), Contains("no such file"));
  }
  SECTION("a regular file is read whole, NUL bytes included; a larger one than allowed is refused") {
    const std::string path = dir.file("blob");
    const std::string bytes("a\0b\xff", 4);
    write_text(path, bytes);
    CHECK(read_file(path) == bytes);
    write_text(path, std::string(100, 'x'));
    const FileContents big = read_regular_file(path, 10);
    CHECK_FALSE(big.ok);
    CHECK(big.data.empty());
    CHECK(big.problem == "is 100 bytes, more than the 10 an input file may have");
    CHECK(read_regular_file(path, 100).ok);
  }
}

TEST_CASE("an evaluation set that is a FIFO, a device or a folder is a DataError, without blocking",
          "[input][evaluation]") {
  TempDir dir;
  SECTION("a FIFO, read directly and through a session") {
    const std::string fifo = make_fifo(dir, "episodes.csv");
    FifoWatchdog watchdog(fifo);
    const std::string direct = message_of<DataError>([&] { load_eval_episodes(fifo, 1, 2); });
    const std::string session = eval_set_error(dir, fifo);
    watchdog.cancel();
    CHECK_FALSE(watchdog.fired());
    CHECK_THAT(direct, Contains(fifo) && Contains("is a FIFO, not a regular file") &&
                           Contains("[evaluation] episodes"));
    CHECK_THAT(session, Contains(fifo) && Contains("is a FIFO, not a regular file"));
  }
  SECTION("a device") {
    CHECK_THAT(eval_set_error(dir, "/dev/null"), Contains("is a character device, not a regular file"));
  }
  SECTION("a folder") {
    CHECK_THAT(eval_set_error(dir, dir.path()), Contains("is a directory, not a regular file"));
  }
}

TEST_CASE("a manifest that is a FIFO, a device or a folder is an IoError, without blocking",
          "[input][manifest]") {
  TempDir dir;
  SECTION("a FIFO") {
    const std::string fifo = make_fifo(dir, "manifest.toml");
    FifoWatchdog watchdog(fifo);
    const std::string m = message_of<IoError>([&] { Manifest::load(fifo); });
    watchdog.cancel();
    CHECK_FALSE(watchdog.fired());
    CHECK_THAT(m,
               Contains("cannot read manifest '" + fifo + "'") && Contains("is a FIFO, not a regular file"));
  }
  SECTION("a device") {
    CHECK_THAT(message_of<IoError>([] { Manifest::load("/dev/null"); }),
               Contains("is a character device, not a regular file"));
  }
  SECTION("a folder") {
    CHECK_THAT(message_of<IoError>([&] { Manifest::load(dir.path()); }),
               Contains("is a directory, not a regular file"));
  }
}

TEST_CASE("aidrl fails at once on a FIFO or /dev/zero as manifest, evaluation set or checkpoint",
          "[input][cli]") {
  TempDir dir;
  SECTION("the manifest is a FIFO") {
    const std::string fifo = make_fifo(dir, "manifest.toml");
    const CommandResult r = run_cli("evaluate " + shell_quote(fifo), dir.path());
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("is a FIFO, not a regular file"));
  }
  SECTION("the manifest is /dev/zero") {
    const CommandResult r = run_cli("evaluate /dev/zero", dir.path());
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("cannot read manifest '/dev/zero'") &&
                             Contains("is a character device, not a regular file"));
  }
  SECTION("the evaluation set is /dev/zero") {
    const std::string manifest = dir.file("m.toml");
    write_text(manifest, tank_manifest("/dev/zero"));
    const CommandResult r = run_cli("evaluate " + shell_quote(manifest), dir.path());
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("evaluation set '/dev/zero' cannot be read: is a character device"));
  }
  SECTION("the checkpoint is /dev/zero") {
    const std::string manifest = dir.file("m.toml");
    write_text(manifest, training_manifest(3, 1000, 1000));
    write_small_eval_set(dir.path());
    const CommandResult r = run_cli("evaluate " + shell_quote(manifest) + " --plugin-path " +
                                        shell_quote(fixture_dir()) + " --checkpoint /dev/zero",
                                    dir.path());
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains("'/dev/zero'") && Contains("is a character device, not a regular file"));
  }
}

// ------------------------------------------------------------ NUL bytes

TEST_CASE("a NUL byte in the evaluation CSV is an error at its line and column, not a shorter number",
          "[input][evaluation]") {
  TempDir dir;
  const std::string path = dir.file("set.csv");
  write_text(path, std::string(kTankHeader) + "0,5,1,1\n1,1" + std::string(1, '\0') + "9,2,3\n");
  const std::string m = message_of<DataError>([&] { load_eval_episodes(path, 1, 2); });
  CHECK_THAT(m, Contains(path + ":3:4: NUL byte"));
}

TEST_CASE("a NUL byte in a manifest is an error at its line and column", "[input][manifest]") {
  TempDir dir;
  SECTION("inside a string, parsed from text") {
    const std::string text = "[plant]\nplugin = \"double" + std::string(1, '\0') + "_tank\"\n";
    CHECK_THAT(message_of<ManifestError>([&] { parse_manifest(text, dir.path()); }),
               Contains("test.toml:2:17: NUL byte"));
  }
  SECTION("in a comment, loaded from a file") {
    const std::string path = dir.file("m.toml");
    write_text(path, "# a note" + std::string(1, '\0') + "\n[plant]\nplugin = \"double_tank\"\n");
    CHECK_THAT(message_of<ManifestError>([&] { Manifest::load(path); }), Contains(path + ":1:9: NUL byte"));
  }
}

// ------------------------------------------------------------ values the plant admits

TEST_CASE("set points and initial states in the evaluation CSV must be ones the plant admits",
          "[input][evaluation]") {
  TempDir dir;
  const std::string path = dir.file("set.csv");
  auto error_for = [&](const std::string &row) {
    write_text(path, std::string(kTankHeader) + "0,5,1,1\n" + row + "\n");
    return eval_set_error(dir, path);
  };
  CHECK_THAT(
      error_for("1,-50,1,1"),
      Contains(path + ":3: column 2 (setpoint_cm): set point -50 cm of output x2 is outside [-10, 20] cm") &&
          Contains("nominal range [0, 10] cm"));
  CHECK_THAT(error_for("1,1e300,1,1"), Contains(path + ":3: column 2 (setpoint_cm): set point 1e+300 cm"));
  CHECK_THAT(
      error_for("1,5,1000000,1"),
      Contains(path + ":3: column 3 (x1_0_cm): initial value 1e+06 cm of state x1 is outside [-10, 20] cm"));
  CHECK_THAT(error_for("1,5,1,20.5"),
             Contains(path + ":3: column 4 (x2_0_cm): initial value 20.5 cm of state x2"));

  // The limits themselves are admitted, and so is the shipped set.
  write_text(path, std::string(kTankHeader) + "0,20,-10,20\n1,-10,20,-10\n");
  CapturingLogger log;
  Session s(parse_manifest(tank_manifest(path), dir.path()), fixture_options(&log));
  CHECK(s.eval_episodes().size() == 2);
  Session shipped(parse_manifest(tank_manifest(eval_episodes_csv()), dir.path()), fixture_options(&log));
  CHECK(shipped.eval_episodes().size() == 100);
}

TEST_CASE("[task] set-point and initial limits lie in the plant's nominal ranges", "[input][task]") {
  const std::string plant = "[plant]\nplugin = \"double_tank\"\n\n[task]\n";  // [task] is line 4
  CHECK_THAT(session_error(plant + "setpoint_min = -50\n"),
             Contains("test.toml:5: [task] setpoint_min: -50 cm for output x2 is outside the plant's nominal "
                      "range [0, 10] cm") &&
                 Contains("leave setpoint_min out"));
  CHECK_THAT(session_error(plant + "episode_steps = 10\nsetpoint_max = 1e300\n"),
             Contains("test.toml:6: [task] setpoint_max: 1e+300 cm for output x2 is outside"));
  CHECK_THAT(session_error(plant + "setpoint_max = inf\n"),
             Contains("test.toml:5: [task] setpoint_max: inf for output x2 is not a finite number"));
  CHECK_THAT(session_error(plant + "initial_state_max = 1e6\n"),
             Contains("test.toml:5: [task] initial_state_max: 1e+06 cm for state x1 is outside the plant's "
                      "nominal range [0, 10] cm"));
  CHECK_THAT(session_error(plant + "initial_state_min = -0.5\n"),
             Contains("test.toml:5: [task] initial_state_min: -0.5 cm for state x1"));
  // Beyond the nominal range but inside the widened one is refused too: the
  // nominal range is what the observation is scaled for.
  CHECK_THAT(session_error(plant + "setpoint_min = 5\nsetpoint_max = 12\n"),
             Contains("test.toml:6: [task] setpoint_max: 12 cm for output x2 is outside"));
  // The ends themselves are admitted.
  CHECK_NOTHROW(open_session(plant + "setpoint_min = 0\nsetpoint_max = 10\ninitial_state_max = 10\n"));
  // An override is checked too, and said to be one.
  Manifest m = parse_manifest(plant, ".");
  m.set_override("task", "setpoint_min", "-50");
  CapturingLogger log;
  const std::string overridden =
      message_of<ManifestError>([&] { Session s(std::move(m), fixture_options(&log)); });
  CHECK_THAT(overridden, Contains("test.toml (command-line override): [task] setpoint_min: -50 cm"));
}

TEST_CASE("aidrl simulate refuses set points and initial levels the plant does not admit", "[input][cli]") {
  TempDir dir;
  const std::string manifest = shell_quote(source_dir() + "/examples/p_prior.toml");
  const CommandResult setpoint =
      run_cli("simulate " + manifest + " --setpoints 2,-50 --steps-each 5", dir.path());
  CHECK(setpoint.exit_status == 1);
  CHECK_THAT(setpoint.output, Contains("--setpoints: set point -50 cm of output x2 is outside [-10, 20] cm"));
  const CommandResult level =
      run_cli("simulate " + manifest + " --setpoints 2 --initial 1e6,1 --steps-each 5", dir.path());
  CHECK(level.exit_status == 1);
  CHECK_THAT(level.output, Contains("--initial: initial value 1e+06 cm of state x1 is outside [-10, 20] cm"));
  CHECK_FALSE(std::filesystem::exists(dir.file("simulation.csv")));
  // Inside the admitted range, beyond the nominal one: runs.
  const CommandResult high =
      run_cli("simulate " + manifest + " --setpoints 12 --initial 15,15 --steps-each 5", dir.path());
  CHECK(high.exit_status == 0);
}

// ------------------------------------------------------------ user strings in messages

TEST_CASE("user strings in errors are escaped: no raw ESC byte reaches the terminal", "[input][quote]") {
  SECTION("a plugin name") {
    const std::string m = session_error("[plant]\nplugin = \"\\u001b[2Jdouble_tank\"\n");
    CHECK_FALSE(has_escape_byte(m));
    CHECK_THAT(m, Contains("'\\x1B[2Jdouble_tank'"));
  }
  SECTION("a key") {
    const std::string m =
        session_error("[plant]\nplugin = \"double_tank\"\n\"\\u001b]0;owned\\u0007\" = 1\n");
    CHECK_FALSE(has_escape_byte(m));
    CHECK_THAT(m, Contains("test.toml:3: [plant] unknown key '\\x1B]0;owned\\x07'"));
  }
  SECTION("a string value") {
    const std::string m =
        session_error("[plant]\nplugin = \"double_tank\"\n[task]\nreward = \"\\u001b[31mabs\"\n");
    CHECK_FALSE(has_escape_byte(m));
    CHECK_THAT(m, Contains("[task] reward: '\\x1B[31mabs' is not one of abs_error|squared_error"));
  }
  SECTION("a section name") {
    const std::string m = message_of<ManifestError>([] { parse_manifest("[\"\\u001b[1m\"]\nx = 1\n", "."); });
    CHECK_FALSE(has_escape_byte(m));
    CHECK_THAT(m, Contains("unknown section [\\x1B[1m]"));
  }
  SECTION("a CSV cell and header") {
    TempDir dir;
    const std::string path = dir.file("set.csv");
    write_text(path, std::string(kTankHeader) + "0,\x1b[2J,1,1\n");
    const std::string cell = message_of<DataError>([&] { load_eval_episodes(path, 1, 2); });
    CHECK_FALSE(has_escape_byte(cell));
    CHECK_THAT(cell, Contains(path + ":2: column 2 (setpoint_cm): '\\x1B[2J' is not a finite number"));
    write_text(path, "\x1b[2Jepisode,a,b,c\n0,1,1,1\n");
    const std::string header = message_of<DataError>([&] { load_eval_episodes(path, 1, 2); });
    CHECK_FALSE(has_escape_byte(header));
    CHECK_THAT(header, Contains("(got '\\x1B[2Jepisode,a,b,c')"));
  }
}

TEST_CASE("a 200 KB value, key or cell is cut in the message", "[input][quote]") {
  const std::string huge(200 * 1024, 'a');
  const std::string tail = "... (204800 bytes)";
  SECTION("a string value") {
    const std::string m =
        session_error("[plant]\nplugin = \"double_tank\"\n[task]\nreward = \"" + huge + "\"\n");
    CHECK(m.size() < 300);
    CHECK_THAT(m, Contains("[task] reward: 'aaaa") && Contains(tail) && Contains("is not one of"));
  }
  SECTION("a plugin name") {
    const std::string m = session_error("[plant]\nplugin = \"" + huge + "\"\n");
    CHECK(m.size() < 600);
    CHECK_THAT(m, Contains(tail));
  }
  SECTION("a key") {
    const std::string m = session_error("[plant]\nplugin = \"double_tank\"\n" + huge + " = 1\n");
    CHECK(m.size() < 1000);  // the list of known keys makes up most of it
    CHECK_THAT(m, Contains("unknown key 'aaaa") && Contains(tail));
  }
  SECTION("a CSV cell") {
    TempDir dir;
    const std::string path = dir.file("set.csv");
    write_text(path, std::string(kTankHeader) + "0," + huge + ",1,1\n");
    const std::string m = message_of<DataError>([&] { load_eval_episodes(path, 1, 2); });
    CHECK(m.size() < 300 + path.size());
    CHECK_THAT(m, Contains(tail));
  }
}

// ------------------------------------------------------------ overrides

TEST_CASE("an override does not hide an invalid value in the manifest", "[input][manifest]") {
  const std::string plant = "[plant]\nplugin = \"double_tank\"\n\n[training]\n";  // [training] is line 4
  auto overridden_error = [&](const std::string &total_steps) {
    Manifest m = parse_manifest(plant + "total_steps = " + total_steps + "\n", ".");
    m.set_override("training", "total_steps", "10");
    CapturingLogger log;
    return message_of<ManifestError>([&] { Session s(std::move(m), fixture_options(&log)); });
  };
  CHECK_THAT(overridden_error("\"abc\""),
             Contains("test.toml:5: [training] total_steps: wrong type: expected an integer, got a string") &&
                 Contains("replaces this value, but the manifest's own value must be valid too"));
  CHECK_THAT(overridden_error("nan"),
             Contains("test.toml:5: [training] total_steps: wrong type: expected an integer, "
                      "got a real (nan)"));
  CHECK_THAT(overridden_error("[1, 2]"),
             Contains("test.toml:5: [training] total_steps: wrong type") && Contains("got a list"));
  CHECK_THAT(overridden_error("-3"),
             Contains("test.toml:5: [training] total_steps: value -3 is out of range"));

  // A valid manifest value is replaced by the override, and overriding twice
  // keeps the last.
  Manifest m = parse_manifest(plant + "total_steps = 5\n", ".");
  m.set_override("training", "total_steps", "10");
  m.set_override("training", "total_steps", "20");
  CapturingLogger log;
  Session s(std::move(m), fixture_options(&log));
  CHECK(s.training().integer("total_steps") == 20);
}

TEST_CASE("aidrl train --steps does not hide an invalid total_steps in the manifest", "[input][cli]") {
  TempDir dir;
  write_small_eval_set(dir.path());
  const std::string manifest = dir.file("m.toml");
  for (const std::string bad : {"\"abc\"", "nan", "[1, 2]"}) {
    std::string text = training_manifest(3, 1000, 1000);
    const std::string good = "total_steps = 1000";
    text.replace(text.find(good), good.size(), "total_steps = " + bad);
    write_text(manifest, text);
    const int line = line_of(text, "total_steps");
    const CommandResult r = run_cli("train " + shell_quote(manifest) +
                                        " --steps 10 --out run --plugin-path " + shell_quote(fixture_dir()),
                                    dir.path());
    INFO("total_steps = " << bad << ": " << r.output);
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.output, Contains(manifest + ":" + std::to_string(line) + ": [training] total_steps: "));
    CHECK_FALSE(std::filesystem::exists(dir.file("run/checkpoints")));
  }
}
