// `aidrl eval-set`: writes the evaluation set a manifest resolves to (the
// drawn one, or its CSV re-written in the canonical format), so it can be
// looked at, kept with a result, or edited and named in `episodes`.
#include "cli.hpp"
#include "output.hpp"

#include <aidrl/core/errors.hpp>
#include <aidrl/core/evaluation.hpp>
#include <aidrl/core/io.hpp>

#include <cstdio>
#include <memory>

namespace aidrl::cli {

namespace {

struct EvalSetOptions : ManifestOptions {
  std::string out = "eval_set.csv";
  bool out_given = false;  ///< --out on the command line: replaced if it exists
  bool force = false;      ///< replace a file at the default --out
};

// Where the set comes from, for people and for --json.
std::string source_of(Session &s) {
  const std::string &episodes = s.evaluation().text("episodes");
  if (!episodes.empty()) return s.manifest().resolve_path(episodes);
  return "drawn: count " + std::to_string(s.evaluation().integer("count")) + ", draw_seed " +
         std::to_string(s.evaluation().integer("draw_seed"));
}

void run_eval_set(const EvalSetOptions &o) {
  OutputFile out{o.out, o.out_given};
  claim_output(out, o.force, "--out");
  install_stop_handlers();  // before the plant is opened
  auto session = open_session(load_manifest(o), o);
  const std::vector<EvalEpisode> &episodes = session->eval_episodes();
  write_file_atomic(o.out, eval_set_csv(episodes, session->plant().info()));
  const std::string source = source_of(*session);
  if (o.json) {
    print_json({{"manifest", o.manifest},
                {"csv", o.out},
                {"episodes", episodes.size()},
                {"source", source},
                {"columns", eval_set_columns(session->plant().info())}});
  } else {
    std::printf("%s: %zu evaluation episodes (%s) written to %s%s\n", o.manifest.c_str(), episodes.size(),
                source.c_str(), o.out.c_str(), replaced_note(out).c_str());
  }
}

}  // namespace

void add_eval_set_command(CLI::App &app) {
  auto eo = std::make_shared<EvalSetOptions>();
  CLI::App *cmd = app.add_subcommand(
      "eval-set", "Write the evaluation set a manifest resolves to as CSV (docs/evaluation-set.md)");
  add_manifest_options(*cmd, *eo);
  CLI::Option *out_opt =
      cmd->add_option(
             "--out", eo->out,
             "CSV file to write; an existing file at the default path is not replaced without --force, "
             "a path given here is")
          ->capture_default_str();
  cmd->add_flag("--force", eo->force, "Replace an existing file at the default --out path");
  cmd->callback([eo, out_opt] {
    eo->out_given = out_opt->count() > 0;
    run_eval_set(*eo);
  });
}

}  // namespace aidrl::cli
