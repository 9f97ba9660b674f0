/// @file compiled_controller.hpp
/// A C export of aidrl (<name>.h/.c compiled into a shared object) loaded
/// with dlopen and stepped in double: the inputs are rounded to float, as
/// the C interface takes them.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace aidrl::compiled_controller {

/// The shared object cannot be loaded or is not the export asked for.
class LoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The export was built for other sizes than the caller's.
class DimensionError : public LoadError {
 public:
  using LoadError::LoadError;
};

/// Sizes of a controller: x, y (and r), u.
struct Dimensions {
  unsigned n_state = 0, n_output = 0, n_input = 0;
  bool operator==(const Dimensions &o) const {
    return n_state == o.n_state && n_output == o.n_output && n_input == o.n_input;
  }
};

/// "2 states, 1 output, 1 input".
std::string describe(const Dimensions &d);

/// One loaded export with its own state (several may share a file).
class CompiledController {
 public:
  /// Loads path exactly as given (RTLD_NOW | RTLD_LOCAL): a path without
  /// '/' is refused, so that no library search path is used. name is the
  /// export name, the prefix of its functions. Throws LoadError.
  CompiledController(const std::string &path, const std::string &name);
  /// The same, and throws DimensionError unless the export has expected's sizes.
  CompiledController(const std::string &path, const std::string &name, const Dimensions &expected);
  ~CompiledController();
  CompiledController(const CompiledController &) = delete;
  CompiledController &operator=(const CompiledController &) = delete;

  const Dimensions &dimensions() const { return dims_; }
  unsigned n_state() const { return dims_.n_state; }
  unsigned n_output() const { return dims_.n_output; }
  unsigned n_input() const { return dims_.n_input; }
  /// The export's provenance text ("key: value" per line).
  const std::string &metadata() const { return metadata_; }
  /// The value of a metadata key ("" if absent).
  std::string metadata_value(const std::string &key) const;
  /// The sample time the export was built for (its metadata), 0 if it says none.
  double sample_time_s() const;
  const std::string &path() const { return path_; }

  /// <name>_reset: clears the controller's memory.
  void reset();
  /// <name>_step with x (n_state), y and r (n_output) rounded to float; u (n_input).
  void step(const double *x, const double *y, const double *r, double *u);

 private:
  using StepFn = void (*)(void *, const float *, const float *, const float *, float *);
  using StateFn = void (*)(void *);
  void *symbol(const std::string &suffix) const;

  std::string path_, name_;
  struct Closer {
    void operator()(void *handle) const;
  };
  std::unique_ptr<void, Closer> handle_;  // closed last: members below point into it
  StateFn init_ = nullptr, reset_ = nullptr;
  StepFn step_ = nullptr;
  Dimensions dims_;
  std::string metadata_;
  std::unique_ptr<std::max_align_t[]> state_;
  std::vector<float> x_, y_, r_, u_;
};

}  // namespace aidrl::compiled_controller
