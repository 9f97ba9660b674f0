/// @file errors.hpp
/// The exception classes of the core. Each class is one kind of failure a
/// user must fix in a different place, so callers (the CLI, the C API, the
/// tests) can tell them apart without parsing messages.
#pragma once

#include <aidrl/plugin.h>

#include <stdexcept>
#include <string>

namespace aidrl {

/// Base of every error the core raises on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A manifest is wrong: unknown key, wrong type, value out of range, missing
/// section. The message names the file, the line and the key.
class ManifestError : public Error {
 public:
  using Error::Error;
};

/// A plugin cannot be found, is not an aidrl plugin, has another ABI major
/// or kind, or violates the ABI (bad descriptor).
class PluginError : public Error {
 public:
  using Error::Error;
};

/// A call into a plugin returned an error status. Carries the status code.
class PluginCallError : public Error {
 public:
  PluginCallError(aidrl_status status, const std::string &message) : Error(message), status_(status) {}
  /// The status code the plugin returned.
  aidrl_status status() const noexcept { return status_; }

 private:
  aidrl_status status_;
};

/// A data file (evaluation set, checkpoint, CSV) is missing or malformed.
class DataError : public Error {
 public:
  using Error::Error;
};

/// A file could not be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

/// Text for a status code, e.g. "AIDRL_E_INVALID_ARG (invalid argument)".
const char *status_name(aidrl_status status) noexcept;

}  // namespace aidrl
