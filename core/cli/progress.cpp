#include "progress.hpp"

#include "output.hpp"

#include <cstdio>
#include <unistd.h>

namespace aidrl::cli {

ProgressDisplay::ProgressDisplay(bool quiet, const PlantInfo &plant)
    : quiet_(quiet),
      tty_(isatty(2) != 0),
      error_unit_(unit_suffix(common_unit(plant.output_units))),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressDisplay::~ProgressDisplay() { finish(); }

void ProgressDisplay::finish() {
  if (drawn_ && tty_) std::fputc('\n', stderr);
  drawn_ = false;
}

static std::string duration_text(double s) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  return buf;
}

void ProgressDisplay::draw(const TrainProgress &p) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = p.total_steps ? static_cast<double>(p.steps) / static_cast<double>(p.total_steps) : 1.0;
  const double rate = p.train_seconds > 0 ? static_cast<double>(p.steps) / p.train_seconds : 0.0;
  const double left = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
  constexpr int width = 24;
  const int filled = static_cast<int>(frac * width + 0.5);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(width - filled), '-');
  char eval[96] = "";
  if (p.has_eval)
    std::snprintf(eval, sizeof eval, "  eval mean |e| %.3f%s", p.last_eval.abs_error_spread.mean,
                  error_unit_.c_str());
  std::fprintf(stderr, "\r[%s] %llu/%llu steps  %.0f steps/s%s  %s left   ", bar.c_str(),
               static_cast<unsigned long long>(p.steps), static_cast<unsigned long long>(p.total_steps), rate,
               eval, duration_text(left).c_str());
  std::fflush(stderr);
  drawn_ = true;
  last_draw_ = now;
}

void ProgressDisplay::on_update(const TrainProgress &p, const LearnerStats &) {
  if (quiet_ || !tty_) return;
  // Redraw at most ten times a second: drawing must not cost training time.
  if (std::chrono::steady_clock::now() - last_draw_ > std::chrono::milliseconds(100) ||
      p.steps >= p.total_steps)
    draw(p);
}

void ProgressDisplay::on_evaluation(const TrainProgress &p, const EvalResult &e) {
  if (quiet_) return;
  if (tty_) {
    draw(p);
    return;
  }
  const double rate = p.train_seconds > 0 ? static_cast<double>(p.steps) / p.train_seconds : 0.0;
  std::fprintf(
      stderr,
      "aidrl: train: step %llu/%llu  update %llu  %.0f steps/s  eval mean return %.3f  mean |e| %.4f%s\n",
      static_cast<unsigned long long>(p.steps), static_cast<unsigned long long>(p.total_steps),
      static_cast<unsigned long long>(p.updates), rate, e.return_spread.mean, e.abs_error_spread.mean,
      error_unit_.c_str());
}

}  // namespace aidrl::cli
