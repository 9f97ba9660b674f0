#include "support.hpp"

#include <catch2/catch.hpp>

#include <aidrl/aidrl.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <sys/wait.h>

namespace fs = std::filesystem;

namespace capi_test {

std::string source_dir() { return AIDRL_TEST_SOURCE_DIR; }
std::string cli_path() { return AIDRL_TEST_CLI; }
std::string example(const std::string &name) { return (fs::path(source_dir()) / "examples" / name).string(); }

std::string read_text(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("test: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TempDir::TempDir() {
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path p = fs::temp_directory_path() / ("aidrl-capi-test-" + std::to_string(rd()));
    std::error_code ec;
    if (fs::create_directory(p, ec)) {
      path_ = p.string();
      return;
    }
  }
  throw std::runtime_error("test: cannot create a temporary folder");
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempDir::file(const std::string &name) const { return (fs::path(path_) / name).string(); }

RunResult run(const std::string &command) {
  RunResult r;
  FILE *pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("test: popen failed for " + command);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string quote(const std::string &arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::map<std::string, double> key_values(const std::string &text) {
  // Lines "key = number", key in [a-z_]; anything else is ignored.
  std::map<std::string, double> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) {
    const std::size_t eq = l.find(" = ");
    if (eq == std::string::npos || eq == 0) continue;
    const std::string key = l.substr(0, eq);
    if (key.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") != std::string::npos) continue;
    const char *start = l.c_str() + eq + 3;
    char *end = nullptr;
    const double v = std::strtod(start, &end);
    if (end != start && *end == '\0') out[key] = v;
  }
  return out;
}

std::string errmsg(uint64_t handle) {
  uint32_t needed = 0;
  aidrl_errmsg(handle, nullptr, 0, &needed);
  std::vector<char> buf(needed + 1);
  aidrl_errmsg(handle, buf.data(), static_cast<uint32_t>(buf.size()), nullptr);
  return buf.data();
}

uint64_t open_text(const std::string &text, const std::string &base_dir) {
  uint64_t h = 0;
  const std::string base = base_dir.empty() ? example("") : base_dir;
  const int32_t st = aidrl_open_text(text.c_str(), base.c_str(), &h);
  INFO(errmsg(0));
  REQUIRE(st == AIDRL_OK);
  return h;
}

std::string residual_manifest(long total_steps, long eval_every) {
  return "[plant]\nplugin = \"double_tank\"\n\n"
         "[prior]\nplugin = \"p_controller\"\n\n"
         "[learner]\nplugin = \"ppo\"\n\n"
         "[training]\nseed = 1\ntotal_steps = " +
         std::to_string(total_steps) + "\neval_every = " + std::to_string(eval_every) +
         "\n\n[evaluation]\nepisodes = \"data/double_tank_eval_episodes.csv\"\n";
}

}  // namespace capi_test
