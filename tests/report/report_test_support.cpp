#include "report_test_support.hpp"

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace report_test {

std::string source_dir() { return AIDRL_TEST_SOURCE_DIR; }
std::string cli_path() { return AIDRL_TEST_CLI; }

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  const fs::path p = fs::temp_directory_path() /
                     ("aidrl-report-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(p);
  fs::create_directories(p);
  path_ = p.string();
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempDir::at(const std::string &relative) const { return (fs::path(path_) / relative).string(); }

void write_text(const std::string &path, const std::string &text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("test: cannot write " + path);
}

std::string read_text(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("test: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool exists(const std::string &path) { return fs::exists(path); }

static std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void write_run(const std::string &dir, const std::string &method, uint64_t seed,
               const std::vector<Eval> &evals, bool finished, const std::string &label, Keys keys) {
  const nlohmann::json info{{"experiment", "synthetic"},
                            {"experiment_file", ""},
                            {"method", method},
                            {"label", label.empty() ? method : label},
                            {"manifest", "/nowhere.toml"},
                            {"seed", seed},
                            {"total_steps", evals.empty() ? 0 : evals.back().steps},
                            {"eval_every", 1000},
                            {"overrides", nlohmann::json::object()},
                            {"status", finished ? "finished" : "running"}};
  write_text(dir + "/run.json", info.dump(2));
  write_text(dir + "/manifest.toml", "[training]\nseed = " + std::to_string(seed) + "\n");
  std::string csv = keys == Keys::current
                        ? "steps,updates,mean_return,std_return,mean_abs_error,std_abs_error\n"
                        : "steps,updates,mean_return,std_return,mean_abs_error_cm,std_abs_error_cm\n";
  for (const Eval &e : evals)
    csv += std::to_string(e.steps) + "," + std::to_string(e.steps / 1000) + "," +
           number(-200.0 * e.mean_abs_error) + ",1," + number(e.mean_abs_error) + ",0.005\n";
  write_text(dir + "/evaluations.csv", csv);
  if (finished) write_text(dir + "/final.ckpt", "");
}

void write_baseline(const std::string &dir, const std::string &name, double mean_abs_error, Keys keys) {
  const bool current = keys == Keys::current;
  const nlohmann::json j{{"name", name},
                         {"label", name},
                         {"manifest", "/nowhere.toml"},
                         {"episodes", 100},
                         {"mean_return", -200.0 * mean_abs_error},
                         {"std_return", 10.0},
                         {current ? "mean_abs_error" : "mean_abs_error_cm", mean_abs_error},
                         {current ? "std_abs_error" : "std_abs_error_cm", 0.05},
                         {"returns", nlohmann::json::array()}};
  write_text(dir + "/baseline.json", j.dump(2));
  write_text(dir + "/manifest.toml", "");
}

std::string run_command(const std::string &command_line, int &status) {
  FILE *p = ::popen(command_line.c_str(), "r");
  if (p == nullptr) throw std::runtime_error("test: cannot run " + command_line);
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int raw = ::pclose(p);
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

}  // namespace report_test
