// What a learner state means, and whether a checkpoint's state fits a
// session: the setup record written with every checkpoint, compared with
// the session's on every load.
#pragma once

#include <aidrl/core/session.hpp>

#include "checkpoint_file.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace aidrl::detail {

/// The session's setup: its learner, prior, plant, sizes and the resolved
/// values the learner's numbers depend on. The session must have a learner.
SetupRecord setup_record_of(Session &session);

/// What a comparison of setups found: errors refuse the load, notes are
/// logged (level, text).
struct SetupCheck {
  std::vector<std::string> errors;
  std::vector<std::pair<int32_t, std::string>> notes;
};

/// Checks a checkpoint's learner against the session's. Version 1 files
/// carry no setup record: only what their manifest text tells is checked,
/// with a warning that says what was not.
SetupCheck check_checkpoint_setup(Session &session, const CheckpointContents &contents,
                                  const std::string &path);

/// The first line where two resolved manifests (or setup meanings) differ,
/// as "[section] a there, b here" ("" when they agree), skipping comments
/// and [training] total_steps.
std::string first_difference(const std::string &there, const std::string &here);

/// The session's learner; throws ManifestError naming the manifest if it has none.
Learner &learner_of(Session &session);

/// Loads a checkpoint's learner blob; the plugin's refusal becomes a
/// DataError naming the checkpoint (the learner keeps its state).
void load_blob(Learner &learner, const std::string &blob, const std::string &path);

}  // namespace aidrl::detail
