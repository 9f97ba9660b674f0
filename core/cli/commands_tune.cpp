// `aidrl tune`: tunes the prior on a simulation plant and writes the
// manifest with the tuned values filled in, so tuning is done once.
#include "cli.hpp"
#include "output.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/tuning.hpp>

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl::cli {

namespace {

struct TuneOptions : ManifestOptions {
  std::string out;
};

void run_tune(TuneOptions o) {
  if (!o.json) default_logger().set_min_level(AIDRL_LOG_INFO);  // the tuner's progress lines
  install_stop_handlers();                                      // before the plant is opened
  auto session = open_session(load_manifest(o), o);
  const TuneReport r = tune_prior(*session);
  if (o.out.empty()) {
    const fs::path m(o.manifest);
    o.out = (m.parent_path() / (m.stem().string() + ".tuned.toml")).string();
  }
  write_file_atomic(o.out, session->resolved_manifest_with_prior(r.after));
  if (o.json) {
    nlohmann::json j{{"manifest", o.manifest},
                     {"out", o.out},
                     {"prior", session->prior()->library().name()},
                     {"tuning_plant", r.plant_name},
                     {"parameters_before", r.before},
                     {"parameters_after", r.after},
                     {"tuning_cost_before_cm", r.cost_before},
                     {"tuning_cost_after_cm", r.cost_after}};
    if (r.eval_after) {
      j["before"] = eval_json(*r.eval_before);
      j.update(eval_json(*r.eval_after));
    }
    print_json(j);
    return;
  }
  std::printf("%s: tuned prior '%s' on plant '%s'\n", o.manifest.c_str(),
              session->prior()->library().name().c_str(), r.plant_name.c_str());
  for (const auto &[name, after] : r.after) {
    auto it = r.before.find(name);
    std::printf("  %-12s %12.6g -> %-12.6g\n", name.c_str(), it == r.before.end() ? after : it->second,
                after);
  }
  std::printf("  tuning cost (mean |e| per step on the tuning episodes): %.6f -> %.6f cm\n", r.cost_before,
              r.cost_after);
  if (r.eval_after) {
    std::printf("  evaluation set before: %s\n", eval_text(*r.eval_before).c_str());
    std::printf("  evaluation set after:  %s\n", eval_text(*r.eval_after).c_str());
  }
  std::printf("tuned manifest written to %s\n", o.out.c_str());
}

}  // namespace

void add_tune_command(CLI::App &app) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App *cmd =
      app.add_subcommand("tune", "Tune the prior on a simulation plant and write the tuned manifest");
  add_manifest_options(*cmd, *o);
  cmd->add_option("--out", o->out, "Tuned manifest to write (default: <manifest>.tuned.toml beside it)");
  cmd->callback([o] { run_tune(*o); });
}

}  // namespace aidrl::cli
