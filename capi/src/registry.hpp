// Handles are ids from a registry, never pointers: a stale or zero id is
// looked up and rejected (AIDRL_E_INVALID_HANDLE) instead of dereferenced,
// and ids are never reused, so an old id cannot reach a newer session.
#pragma once

#include "handle.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace aidrl::capi {

/// Adds an open session; returns its id (never 0).
uint64_t register_handle(std::shared_ptr<Handle> h);
/// The session with this id, or nullptr. The shared_ptr keeps it alive for
/// the caller's call even if another thread closes it meanwhile.
std::shared_ptr<Handle> find_handle(uint64_t id);
/// Removes the id; returns the session (nullptr if it was not open).
std::shared_ptr<Handle> unregister_handle(uint64_t id);

/// The calling thread's error for calls that had no open handle.
struct ThreadError {
  int32_t status = AIDRL_OK;
  std::string message;
};
ThreadError &thread_error();

}  // namespace aidrl::capi
