// `aidrl export`: the trained controller as code that runs without aidrl
// (docs/deploying.md), optionally verified against the toolkit's own
// control step.
#include "arguments.hpp"
#include "cli.hpp"
#include "output.hpp"

#include <aidrl/core/controller_export.hpp>
#include <aidrl/core/controller_model.hpp>
#include <aidrl/core/errors.hpp>
#include <aidrl/core/export_check.hpp>
#include <aidrl/core/io.hpp>
#include <aidrl/core/quote.hpp>
#include <aidrl/core/stop_request.hpp>
#include <aidrl/core/trainer.hpp>

#include <cinttypes>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace aidrl::cli {
namespace {

struct ExportOptions : ManifestOptions {
  std::string source;  ///< run folder or checkpoint file; "" for a prior alone
  std::string format;
  std::string out;
  std::string name = "aidrl_controller";
  bool verify = false;
  bool force = false;
  double tolerance = 1e-5;
};

/// The checkpoint a run folder or file names: a file as given; a folder's
/// final.ckpt, else its newest checkpoint.
std::string checkpoint_of(const std::string &source) {
  std::error_code ec;
  if (!fs::is_directory(source, ec)) return source;
  const fs::path final_ckpt = fs::path(source) / "final.ckpt";
  if (fs::is_regular_file(final_ckpt, ec)) return final_ckpt.string();
  const std::string latest = find_latest_checkpoint(source);
  if (latest.empty())
    throw Error(
        "run folder " + quoted(source) +
        " holds no checkpoint (final.ckpt or checkpoints/*.ckpt); train first, or name a checkpoint file");
  return latest;
}

/// The files a format writes, so that existing ones are refused before
/// anything is written.
std::vector<std::string> files_of(const std::string &format, const std::string &dir,
                                  const std::string &name) {
  const fs::path d(dir);
  if (format == "c") return {(d / (name + ".h")).string(), (d / (name + ".c")).string()};
  if (format == "matlab") return {(d / (name + ".m")).string(), (d / (name + "_weights.m")).string()};
  return {(d / (name + ".onnx")).string(), (d / (name + "_check.py")).string()};
}

void refuse_existing(const std::vector<std::string> &files, bool force) {
  if (force) return;
  std::error_code ec;
  for (const std::string &f : files)
    if (fs::exists(f, ec))
      throw Error("--out: " + quoted(f) +
                  " already exists; choose another --out or --name, or pass --force to replace it");
}

ControllerProvenance provenance_of(const ExportOptions &o, Session &s, const std::string &checkpoint,
                                   uint64_t steps) {
  ControllerProvenance p;
  p.aidrl_version = AIDRL_VERSION_STRING;
  p.manifest_path = o.manifest;
  char hash[32];
  std::snprintf(hash, sizeof hash, "fnv1a64:%016" PRIx64, fnv1a64(read_file(o.manifest)));
  p.manifest_hash = hash;
  p.plant_plugin = s.plant().library().name();
  if (s.prior() != nullptr) p.prior_plugin = s.prior()->library().name();
  if (s.learner() != nullptr) p.learner_plugin = s.learner()->library().name();
  p.checkpoint = checkpoint;
  p.trained_steps = steps;
  return p;
}

std::vector<std::string> write_export(const ControllerModel &m, const ExportOptions &o) {
  if (o.format == "c") return write_c_export(m, o.out, o.name);
  if (o.format == "matlab") return write_matlab_export(m, o.out, o.name);
  return write_onnx_export(m, o.out, o.name);
}

void print_check(const ExportCheck &c, const PlantInfo &plant) {
  const std::string unit = plant.input_units.empty() ? "" : " " + plant.input_units.front();
  std::printf("verify (%s): largest input difference %.3g%s over %" PRIu64 " samples%s%s (tolerance %.3g)\n",
              c.format.c_str(), c.max_input_difference, unit.c_str(), c.samples,
              c.worst.empty() ? "" : ", at ", c.worst.c_str(), c.tolerance);
  if (c.toolkit && c.deployed) {
    std::printf("  toolkit:  %s\n", eval_text(*c.toolkit, plant).c_str());
    std::printf("  exported: %s\n", eval_text(*c.deployed, plant).c_str());
  }
  if (c.format == "c")
    std::printf("  step %.0f ns here (%.0f ns with -march=native); stack %" PRIu64 " bytes; flash %" PRIu64
                " bytes read-only (code and weights) + %" PRIu64 " bytes data, as compiled here\n",
                c.step_ns, c.native_step_ns, c.stack_bytes, c.text_bytes, c.data_bytes);
  if (c.format == "onnx")
    std::printf("  onnx.checker.check_model: %s\n", c.onnx_checker_passed ? "passed" : "FAILED");
  std::printf("verify: %s\n", c.passed() ? "passed" : "FAILED");
}

nlohmann::json check_json(const ExportCheck &c, const PlantInfo &plant) {
  nlohmann::json j;
  j["format"] = c.format;
  j["passed"] = c.passed();
  j["max_input_difference"] = c.max_input_difference;
  j["tolerance"] = c.tolerance;
  j["samples"] = c.samples;
  if (c.toolkit) j["toolkit"] = eval_json(*c.toolkit, plant);
  if (c.deployed) j["exported"] = eval_json(*c.deployed, plant);
  if (c.format == "c") {
    j["step_ns"] = c.step_ns;
    j["native_step_ns"] = c.native_step_ns;
    j["stack_bytes"] = c.stack_bytes;
    j["text_bytes"] = c.text_bytes;
    j["data_bytes"] = c.data_bytes;
  }
  if (c.format == "onnx") j["onnx_checker_passed"] = c.onnx_checker_passed;
  return j;
}

void run_export(const ExportOptions &o) {
  if (const std::string problem = export_name_problem(o.name); !problem.empty())
    throw Error("--name " + quoted(o.name) + " " + problem);
  install_stop_handlers();
  auto session = open_session(load_manifest(o), o);
  std::string checkpoint;
  uint64_t steps = 0;
  if (session->learner() != nullptr) {
    if (o.source.empty())
      throw Error(quoted(o.manifest) +
                  " has a [learner]: name its trained run folder or checkpoint, "
                  "e.g. aidrl export runs/x --manifest " +
                  o.manifest + " --format " + o.format + " --out DIR");
    checkpoint = checkpoint_of(o.source);
    steps = load_learner_from_checkpoint(*session, checkpoint);
  } else if (!o.source.empty()) {
    throw Error(quoted(o.manifest) + " has no [learner], so " + quoted(o.source) +
                " has nothing to load into; export the prior alone without it, or use the manifest it was "
                "trained with");
  }
  const ControllerModel model =
      describe_controller(session->plant(), session->prior(), session->learner(), session->task(),
                          provenance_of(o, *session, checkpoint, steps));
  make_dirs(o.out);
  refuse_existing(files_of(o.format, o.out, o.name), o.force);
  const std::vector<std::string> written = write_export(model, o);
  nlohmann::json j;
  if (!o.json)
    for (const std::string &f : written) std::printf("wrote %s\n", f.c_str());
  j["files"] = written;
  if (!o.verify) {
    if (o.json) print_json(j);
    return;
  }
  ExportCheck check =
      check_export(*session, model, o.format, o.out, o.name, (fs::path(o.out) / ".verify").string());
  check.tolerance = o.tolerance;
  if (o.json) {
    j["verify"] = check_json(check, session->plant().info());
    print_json(j);
  } else {
    print_check(check, session->plant().info());
  }
  if (!check.passed())
    throw Error("export verification failed: " +
                std::string(check.max_input_difference > check.tolerance
                                ? "the input differs by more than --tolerance"
                                : "the figures differ") +
                "; the files are kept in " + quoted(o.out) + " for a look");
}

}  // namespace

void add_export_command(CLI::App &app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App *cmd = app.add_subcommand(
      "export",
      "Write the trained controller (prior + policy) as C, MATLAB/Octave or ONNX code, optionally verified");
  cmd->add_option("source", o->source, "Run folder or checkpoint of the learner (none: the prior alone)");
  cmd->add_option("--manifest", o->manifest, "The manifest the controller was trained with")
      ->required()
      ->check(input_file("manifest"));
  cmd->add_option("--format", o->format, "c | matlab | onnx")
      ->required()
      ->check(CLI::IsMember({"c", "matlab", "onnx"}));
  cmd->add_option("--out", o->out, "Folder to write the export into (created if needed)")->required();
  cmd->add_option("--name", o->name, "Prefix of the files and identifiers (default aidrl_controller)");
  cmd->add_flag("--verify", o->verify,
                "Run the export beside the toolkit's control step over the evaluation set and compare");
  cmd->add_option("--tolerance", o->tolerance, "Largest input difference --verify accepts (default 1e-5)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--force", o->force, "Replace export files already in --out");
  cmd->add_option("--set", o->overrides, "Override a manifest value: section.key=value, repeatable");
  cmd->add_option("--plugin-path", o->plugin_dirs, "Extra folder to search for plugins first, repeatable");
  cmd->add_flag("--json", o->json, "Print one JSON object instead of text");
  add_verbose_flag(*cmd, o->verbose);
  cmd->callback([o] { run_export(*o); });
}

}  // namespace aidrl::cli
