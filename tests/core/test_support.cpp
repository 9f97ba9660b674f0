#include "test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace aidrl_test {

std::string source_dir() { return AIDRL_TEST_SOURCE_DIR; }
std::string fixture_dir() { return AIDRL_TEST_FIXTURE_DIR; }
std::string build_plugin_dir() { return AIDRL_TEST_BUILD_PLUGIN_DIR; }
std::string cli_path() { return AIDRL_TEST_CLI; }
std::string eval_episodes_csv() { return source_dir() + "/examples/data/double_tank_eval_episodes.csv"; }

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  const fs::path p = fs::temp_directory_path() /
                     ("aidrl-core-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(p);
  fs::create_directories(p);
  path_ = p.string();
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempDir::file(const std::string &name) const { return (fs::path(path_) / name).string(); }

EnvGuard::EnvGuard(const char *name, const char *value) : name_(name) {
  if (const char *old = std::getenv(name)) {
    had_ = true;
    old_ = old;
  }
  if (value != nullptr)
    ::setenv(name, value, 1);
  else
    ::unsetenv(name);
}

EnvGuard::~EnvGuard() {
  if (had_)
    ::setenv(name_.c_str(), old_.c_str(), 1);
  else
    ::unsetenv(name_.c_str());
}

void CapturingLogger::log(int level, const std::string &source, const std::string &message) {
  std::lock_guard<std::mutex> lock(mutex_);
  lines_.emplace_back(level, source + ": " + message);
}

std::vector<std::string> CapturingLogger::messages(int min_level) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto &[level, text] : lines_)
    if (level >= min_level) out.push_back(text);
  return out;
}

std::string read_text(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("test: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string &path, const std::string &text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("test: cannot write " + path);
}

std::vector<std::string> lines_of(const std::string &text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // the shipped data files end lines with CRLF
    out.push_back(line);
  }
  return out;
}

aidrl::SessionOptions fixture_options(aidrl::Logger *logger) {
  aidrl::SessionOptions o;
  o.logger = logger;
  o.plugin_dirs = {fixture_dir()};
  return o;
}

aidrl::Manifest parse_manifest(const std::string &text, const std::string &dir) {
  return aidrl::Manifest::parse(text, "test.toml", dir);
}

std::string write_small_eval_set(const std::string &dir) {
  const std::vector<std::string> all = lines_of(read_text(eval_episodes_csv()));
  std::string text;
  for (std::size_t i = 0; i < 6 && i < all.size(); ++i) text += all[i] + "\n";
  const std::string path = (fs::path(dir) / "eval5.csv").string();
  write_text(path, text);
  return path;
}

std::string training_manifest(uint64_t seed, uint64_t total_steps, uint64_t eval_every,
                              uint64_t episodes_per_update, const std::string &learner_extra) {
  return "[plant]\nplugin = \"double_tank\"\n\n"
         "[prior]\nplugin = \"p_controller\"\n\n"
         "[learner]\nplugin = \"test_learner\"\nexpected_episode_steps = 200\n" +
         learner_extra +
         "\n[task]\nepisode_steps = 200\n\n"
         "[training]\nseed = " +
         std::to_string(seed) + "\ntotal_steps = " + std::to_string(total_steps) +
         "\nepisodes_per_update = " + std::to_string(episodes_per_update) +
         "\neval_every = " + std::to_string(eval_every) + "\n\n[evaluation]\nepisodes = \"eval5.csv\"\n";
}

std::string shell_quote(const std::string &word) {
  std::string out = "'";
  for (char c : word) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

CommandResult run_command(const std::string &command_line, bool merge_stderr) {
  const std::string full = command_line + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  CommandResult result;
  FILE *pipe = ::popen(full.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("test: popen failed for " + full);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) result.output.append(buf, n);
  const int status = ::pclose(pipe);
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string write_experiment(const TempDir &dir, uint64_t total_steps, const std::string &method_a_set) {
  const std::string eval = aidrl_test::write_small_eval_set(dir.path());
  aidrl_test::write_text(dir.file("method.toml"),
                         "[plant]\nplugin = \"double_tank\"\n[prior]\nplugin = \"p_controller\"\n"
                         "[learner]\nplugin = \"test_learner\"\n[evaluation]\nepisodes = \"" +
                             eval + "\"\n");
  aidrl_test::write_text(
      dir.file("experiment.toml"),
      "[experiment]\nname = \"x\"\nseeds = [1, 2, 3]\ntotal_steps = " + std::to_string(total_steps) +
          "\neval_every = " + std::to_string(total_steps / 4) +
          "\n[[baseline]]\nname = \"P prior\"\nmanifest = \"method.toml\"\n"
          "[[method]]\nname = \"A\"\nmanifest = \"method.toml\"\n" +
          method_a_set +
          "[[method]]\nname = \"B\"\nmanifest = \"method.toml\"\nset = { \"learner.noise_std\" = 0.3 }\n");
  return dir.file("experiment.toml");
}

}  // namespace aidrl_test
