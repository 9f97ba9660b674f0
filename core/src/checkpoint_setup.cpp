#include <aidrl/core/errors.hpp>
#include <aidrl/core/trainer.hpp>

#include "checkpoint_setup.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace aidrl {

namespace detail {

namespace {

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string exact_list(const std::vector<double> &values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + exact(values[i]);
  return out + "]";
}

// The resolved values the learner's numbers depend on: how the plant's state
// and set point are scaled into its observation, how its action is scaled
// into the plant's input, and its own section (network shape and the values
// it was created with). Resolved values, so a default spelled out or left
// out is the same.
std::string learner_meaning(Session &session) {
  const Task &t = session.task();
  std::string m;
  auto line = [&m](const std::string &key, const std::string &value) { m += key + " = " + value + "\n"; };
  // The plant's declared state range scales the state (no manifest key).
  line("[plant] state_min (observation scaling)", exact_list(t.obs_state_min));
  line("[plant] state_max (observation scaling)", exact_list(t.obs_state_max));
  line("[task] setpoint_min", exact_list(t.setpoint_min));
  line("[task] setpoint_max", exact_list(t.setpoint_max));
  line("[task] integral_error", t.integral_error ? "true" : "false");
  if (t.integral_error) {
    line("[task] integral_scale", exact(t.integral_scale));
    line("[task] integral_clip", exact(t.integral_clip));
  }
  // One input keeps the scalar form, so checkpoints written before the
  // per-input values load unchanged.
  auto per_input = [](const std::vector<double> &v) { return v.size() == 1 ? exact(v[0]) : exact_list(v); };
  line("[task] action_scale", per_input(t.action_scale));
  line("[task] action_offset", per_input(t.action_offset));
  if (const ParamSet *learner = session.learner_params())
    for (const auto &[name, value] : learner->values()) line("[learner] " + name, format_value(value));
  return m;
}

std::vector<std::string> lines_of(const std::string &text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

using Settings =
    std::vector<std::pair<std::string, std::string>>;  // (section, line without its unit comment)

// The setting lines of a resolved manifest. Comments are skipped: the header
// names the manifest's path, which may be spelled another way in another
// folder; so is [training] total_steps.
Settings settings_of(const std::string &text) {
  Settings out;
  std::string section;
  for (std::string line : lines_of(text)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[' && line.find(" = ") == std::string::npos) {  // a section header
      section = line;
      continue;
    }
    const std::size_t comment = line.find("  # ");
    if (comment != std::string::npos) line.erase(comment);
    // The target may be raised (train on with --steps): it does not
    // change what the steps so far mean.
    if (section == "[training]" && line.rfind("total_steps = ", 0) == 0) continue;
    out.emplace_back(section, line);
  }
  return out;
}

std::string shown(const Settings &v, std::size_t k) {
  if (k >= v.size()) return std::string("nothing");
  return v[k].first.empty() ? v[k].second : v[k].first + " " + v[k].second;
}

std::string learner_kind(const SetupRecord &r) {
  return r.prior_plugin.empty()
             ? "a plain '" + r.learner_plugin + "' learner (no prior)"
             : "a residual '" + r.learner_plugin + "' learner on prior '" + r.prior_plugin + "'";
}

// The checks a version-1 checkpoint allows: learner, prior, plant.
SetupCheck compare_setup_partially(const SetupRecord &was, const SetupRecord &now, const std::string &path) {
  SetupCheck check;
  const std::string ckpt = "checkpoint '" + path + "'";
  if (was.learner_plugin != now.learner_plugin)
    check.errors.push_back(ckpt + " holds a '" + was.learner_plugin +
                           "' learner, but the manifest's learner is '" + now.learner_plugin + "'");
  if (was.prior_plugin != now.prior_plugin)
    check.errors.push_back(
        ckpt + " was written for " + learner_kind(was) + "; this manifest has " +
        (now.prior_plugin.empty() ? "no prior (plain)" : "prior '" + now.prior_plugin + "' (residual)"));
  // Training in simulation and deploying on the rig is the point: the
  // plant may differ, but it is worth a line in the log.
  if (!was.plant_plugin.empty() && was.plant_plugin != now.plant_plugin)
    check.notes.push_back({AIDRL_LOG_INFO, ckpt + " was trained on plant '" + was.plant_plugin +
                                               "'; this manifest's plant is '" + now.plant_plugin + "'"});
  return check;
}

SetupCheck compare_setup(const SetupRecord &was, const SetupRecord &now, const std::string &path) {
  SetupCheck check = compare_setup_partially(was, now, path);
  const std::string ckpt = "checkpoint '" + path + "'";
  if (was.n_obs != now.n_obs || was.n_action != now.n_action)
    check.errors.push_back(ckpt + " was written for observation size " + std::to_string(was.n_obs) +
                           " and action size " + std::to_string(was.n_action) + "; this manifest gives " +
                           std::to_string(now.n_obs) + " and " + std::to_string(now.n_action) +
                           " (the plant's sizes and [task] integral_error decide them)");
  if (was.meaning_hash != now.meaning_hash)
    check.errors.push_back(ckpt + " was written with other learner settings (" +
                           first_difference(was.meaning, now.meaning) + ")");
  // The plugin's state format has its own version: it decides what loads.
  if (was.learner_plugin == now.learner_plugin && was.learner_version != now.learner_version)
    check.notes.push_back({AIDRL_LOG_WARNING, ckpt + " was written by learner '" + was.learner_plugin + "' " +
                                                  was.learner_version + "; this is " + now.learner_version});
  return check;
}

// The plugin a version-1 checkpoint's resolved manifest names for section
// ("" if the section is absent): all such a file can say of its setup.
std::string plugin_in_manifest(const std::string &manifest, const std::string &section) {
  const std::string head = "\n[" + section + "]\nplugin = \"";
  const std::size_t at = manifest.find(head);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + head.size();
  const std::size_t end = manifest.find('"', begin);
  return end == std::string::npos ? "" : manifest.substr(begin, end - begin);
}

}  // namespace

SetupRecord setup_record_of(Session &session) {
  const Learner &learner = *session.learner();
  SetupRecord r;
  r.learner_plugin = learner.library().name();
  r.learner_version = learner.library().descriptor().version;
  r.prior_plugin = session.prior() ? session.prior()->library().name() : "";
  r.plant_plugin = session.plant().library().name();
  r.n_obs = learner.n_obs();
  r.n_action = learner.n_action();
  r.meaning = learner_meaning(session);
  r.meaning_hash = fnv1a64(r.meaning);
  return r;
}

std::string first_difference(const std::string &there, const std::string &here) {
  const Settings a = settings_of(there), b = settings_of(here);
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i < a.size() && i < b.size() && a[i] == b[i]) continue;
    return shown(a, i) + " there, " + shown(b, i) + " here";
  }
  return "";
}

SetupCheck check_checkpoint_setup(Session &session, const CheckpointContents &c, const std::string &path) {
  const SetupRecord now = setup_record_of(session);
  if (c.setup) return compare_setup(*c.setup, now, path);
  SetupRecord was;
  was.learner_plugin = c.learner_name;
  was.prior_plugin = plugin_in_manifest(c.manifest, "prior");
  was.plant_plugin = plugin_in_manifest(c.manifest, "plant");
  SetupCheck check = compare_setup_partially(was, now, path);
  check.notes.push_back(
      {AIDRL_LOG_WARNING,
       "checkpoint '" + path + "' has format version " + std::to_string(c.version) +
           ", which records no learner setup: its observation and action sizes and the [task] and "
           "[learner] values it was trained with were not checked; make sure this manifest is the "
           "one it was trained with"});
  return check;
}

void load_blob(Learner &learner, const std::string &blob, const std::string &path) {
  try {
    learner.load(std::vector<uint8_t>(blob.begin(), blob.end()));
  } catch (const PluginCallError &e) {
    throw DataError("checkpoint '" + path + "': " + e.what());
  }
}

Learner &learner_of(Session &session) {
  if (session.learner() == nullptr)
    throw ManifestError(session.manifest().path() + ": a checkpoint needs a [learner] section to load into");
  return *session.learner();
}

}  // namespace detail

uint64_t load_learner_from_checkpoint(Session &session, const std::string &path) {
  Learner &learner = detail::learner_of(session);
  const detail::CheckpointContents c = detail::read_checkpoint_file(path);
  const detail::SetupCheck check = detail::check_checkpoint_setup(session, c, path);
  if (!check.errors.empty())
    throw DataError(check.errors.front() +
                    "; use the manifest it was trained with (its run folder's manifest.toml)");
  detail::load_blob(learner, c.learner_blob, path);
  for (const auto &[level, note] : check.notes) session.logger()->log(level, "checkpoint", note);
  return c.steps;
}

}  // namespace aidrl
