// The session the checkpoint target and its seed generator share: the
// double tank with a small PPO learner (checkpoint_session.toml), its
// plugins taken from the build tree and its log messages discarded.
#pragma once

#include <aidrl/core/session.hpp>

#include <memory>

namespace aidrl::fuzz {

// Opens the session over checkpoint_session.toml. Throws what Session does.
std::unique_ptr<Session> open_checkpoint_session();

}  // namespace aidrl::fuzz
