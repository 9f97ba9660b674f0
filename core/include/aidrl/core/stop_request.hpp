/// @file stop_request.hpp
/// A stop request (Ctrl-C, SIGTERM, SIGHUP in the CLI; the C API's stop
/// call) ends a closed-loop run at the next sample: the loop that notices it
/// throws StopRequested, and the plant's owner leaves the device safe on
/// the way out (its destructor calls safe_stop).
#pragma once

#include <aidrl/core/errors.hpp>
#include <aidrl/core/logging.hpp>

#include <string>

namespace aidrl {

/// A run ended early because a stop was requested. Not a failure of the
/// run's inputs: the CLI exits with 128 + the signal's number for it.
class StopRequested : public Error {
 public:
  using Error::Error;
};

/// Whether a stop has been requested (stop may be null: never).
inline bool stop_requested(const StopFlag *stop) noexcept {
  return stop != nullptr && stop->load(std::memory_order_relaxed);
}

/// Throws StopRequested("stopped on request " + where) if a stop has been
/// requested. Called once per sample by the loops that drive a plant.
inline void throw_if_stop_requested(const StopFlag *stop, const std::string &where) {
  if (stop_requested(stop)) throw StopRequested("stopped on request " + where);
}

}  // namespace aidrl
