// The test helpers themselves: a child's arguments, environment, working
// folder and streams arrive as given; waiting, signals and kill report how
// it ended; the faults (a missing program, a stream that is not a pipe, a
// closed pipe) are errors that name the program, never a dead test runner.
#include "support/child_process.hpp"
#include "support/files.hpp"

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

using aidrl_test::ChildProcess;
using aidrl_test::now_s;
using aidrl_test::read_text;
using aidrl_test::SpawnOptions;
using aidrl_test::Stream;
using aidrl_test::TempDir;

namespace {

/** /bin/sh -c script, its stdout a pipe. */
SpawnOptions shell(const std::string &script) {
  SpawnOptions o;
  o.program = "/bin/sh";
  o.args = {"-c", script};
  o.out = Stream::pipe();
  return o;
}

/** Whether a process with this pid exists (a reaped child does not). */
bool process_exists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

/** Sets a signal's disposition for a scope. */
class SignalDisposition {
 public:
  SignalDisposition(int sig, void (*handler)(int)) : sig_(sig) { saved_ = ::signal(sig, handler); }
  ~SignalDisposition() { ::signal(sig_, saved_); }
  SignalDisposition(const SignalDisposition &) = delete;
  SignalDisposition &operator=(const SignalDisposition &) = delete;

 private:
  int sig_;
  void (*saved_)(int);
};

}  // namespace

TEST_CASE("child process: arguments, environment, stdout pipe and exit code", "[support]") {
  SpawnOptions o = shell("echo \"$1\"; echo \"$AIDRL_TEST_VALUE\"; echo \"${HOME-unset}\"; exit 3");
  o.args.push_back("child");      // $0
  o.args.push_back("two words");  // $1: one argument, no shell splitting
  o.env["AIDRL_TEST_VALUE"] = "from the test";
  o.env_unset.push_back("HOME");
  ChildProcess child(o);
  CHECK(child.read_line(10.0) == std::optional<std::string>("two words"));
  CHECK(child.read_line(10.0) == std::optional<std::string>("from the test"));
  CHECK(child.read_line(10.0) == std::optional<std::string>("unset"));
  CHECK_FALSE(child.read_line(10.0).has_value());  // end of file
  const auto status = child.wait_for(10.0);
  REQUIRE(status.has_value());
  CHECK(status->exited);
  CHECK(status->code == 3);
  CHECK(status->signal == 0);
  CHECK(status->text() == "exit code 3");
  CHECK_FALSE(child.running());
}

TEST_CASE("child process: stdin pipe, and end of file when it is closed", "[support]") {
  SpawnOptions o;
  o.program = "/bin/cat";
  o.in = Stream::pipe();
  o.out = Stream::pipe();
  ChildProcess cat(o);
  cat.write("first line\nsecond ");
  CHECK(cat.read_line(10.0) == std::optional<std::string>("first line"));
  cat.write("half\n");
  CHECK(cat.read_line(10.0) == std::optional<std::string>("second half"));
  cat.close_stdin();
  const auto status = cat.wait_for(10.0);
  REQUIRE(status.has_value());
  CHECK(status->text() == "exit code 0");
}

TEST_CASE("child process: stdout and stderr into files, in a given folder", "[support]") {
  TempDir dir("support");
  ChildProcess child("/bin/sh", {"-c", "pwd; echo to stderr >&2"}, dir.file("out.txt"), dir.file("err.txt"),
                     dir.path());
  const auto status = child.wait_for(10.0);
  REQUIRE(status.has_value());
  CHECK(status->code == 0);
  CHECK(read_text(dir.file("out.txt")) == std::filesystem::canonical(dir.path()).string() + "\n");
  CHECK(read_text(dir.file("err.txt")) == "to stderr\n");
}

TEST_CASE("child process: a timeout, a signal and kill", "[support]") {
  SECTION("wait_for and read_line give up after their timeout while the child runs") {
    ChildProcess sleeper(shell("exec sleep 30"));
    const double start = now_s();
    CHECK_FALSE(sleeper.wait_for(0.05).has_value());
    CHECK_FALSE(sleeper.read_line(0.05).has_value());
    CHECK(now_s() - start >= 0.1);
    CHECK(now_s() - start < 10.0);
    CHECK(sleeper.running());
    const aidrl_test::ExitStatus killed = sleeper.kill();
    CHECK_FALSE(killed.exited);
    CHECK(killed.signal == SIGKILL);
    CHECK(killed.text() == "killed by signal 9");
    CHECK(sleeper.kill().signal == SIGKILL);  // again: the same status, no other process signalled
  }
  SECTION("a signal the test runner ignores reaches the child at its default disposition") {
    const SignalDisposition ignored(SIGTERM, SIG_IGN);
    ChildProcess sleeper(shell("exec sleep 30"));
    sleeper.send(SIGTERM);
    const auto status = sleeper.wait_for(10.0);
    REQUIRE(status.has_value());
    CHECK_FALSE(status->exited);
    CHECK(status->signal == SIGTERM);
  }
  SECTION("the destructor ends a child that is still running") {
    pid_t pid = -1;
    {
      ChildProcess sleeper(shell("exec sleep 30"));
      pid = sleeper.pid();
      REQUIRE(process_exists(pid));
    }
    CHECK_FALSE(process_exists(pid));
  }
  SECTION("with a grace period, the destructor lets a child end on the end of its stdin") {
    TempDir dir("support");
    SpawnOptions o;
    o.program = "/bin/sh";
    o.args = {"-c", "cat >/dev/null; echo ended by itself > " + dir.file("note.txt")};
    o.in = Stream::pipe();
    o.grace_s = 10.0;
    { ChildProcess reader(o); }
    CHECK(read_text(dir.file("note.txt")) == "ended by itself\n");
  }
}

TEST_CASE("child process: faults are errors that name the program", "[support]") {
  SECTION("a program that does not exist") {
    SpawnOptions o;
    o.program = "/nonexistent/aidrl-program";
    CHECK_THROWS_WITH(ChildProcess(o), Catch::Contains("cannot start /nonexistent/aidrl-program") &&
                                           Catch::Contains("No such file or directory"));
  }
  SECTION("stderr as a pipe") {
    SpawnOptions o = shell("true");
    o.err = Stream::pipe();
    CHECK_THROWS_AS(ChildProcess(o), std::invalid_argument);
  }
  SECTION("writing to a stdin or reading from a stdout that is not a pipe") {
    SpawnOptions o = shell("true");
    o.out = Stream::null();
    ChildProcess child(o);
    CHECK_THROWS_WITH(child.write("x"), Catch::Contains("the stdin of /bin/sh is not a pipe"));
    CHECK_THROWS_WITH(child.read_line(1.0), Catch::Contains("the stdout of /bin/sh is not a pipe"));
  }
  SECTION("writing to a child that closed its stdin fails with EPIPE, not SIGPIPE") {
    SpawnOptions o = shell("exec 0<&-; echo closed; exec sleep 30");
    o.in = Stream::pipe();
    ChildProcess child(o);
    REQUIRE(child.read_line(10.0) == std::optional<std::string>("closed"));
    CHECK_THROWS_WITH(
        child.write("anyone there?\n"),
        Catch::Contains("cannot write to the stdin of /bin/sh") && Catch::Contains("Broken pipe"));
    CHECK(child.running());
  }
}

TEST_CASE("temp dir: a fresh folder, removed with its subfolders", "[support]") {
  std::string path;
  {
    TempDir dir("support");
    path = dir.path();
    CHECK(std::filesystem::is_directory(path));
    CHECK(std::filesystem::path(path).filename().string().rfind("aidrl-support-", 0) == 0);
    std::filesystem::create_directories(dir.file("a/b"));
    std::ofstream(dir.file("a/b/c.txt")) << "content";
    CHECK(read_text(dir.file("a/b/c.txt")) == "content");
    CHECK(read_text(dir.file("missing.txt")).empty());
  }
  CHECK_FALSE(std::filesystem::exists(path));
}
