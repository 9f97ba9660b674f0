/// @file compiled_controller.cpp
/// CompiledController: dlopen, dlsym of the <name>_* interface of the C
/// export (docs/deploying.md), the state allocated from <name>_state_size().
#include "compiled_controller.hpp"

#include <dlfcn.h>

#include <cstdlib>

namespace aidrl::compiled_controller {

namespace {

std::string plural(unsigned n, const char *one, const char *many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// A C export's state is a few doubles per signal; more is not an export.
constexpr unsigned long kMaxStateBytes = 1ul << 20;

}  // namespace

std::string describe(const Dimensions &d) {
  return plural(d.n_state, "state", "states") + ", " + plural(d.n_output, "output", "outputs") + ", " +
         plural(d.n_input, "input", "inputs");
}

void CompiledController::Closer::operator()(void *handle) const { dlclose(handle); }

CompiledController::CompiledController(const std::string &path, const std::string &name)
    : path_(path), name_(name) {
  if (path.find('/') == std::string::npos)
    throw LoadError("'" + path + "' is not a path: give a path, ./" + path +
                    " for the current folder (no library search path is used)");
  dlerror();
  handle_.reset(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL));
  if (!handle_) {
    const char *why = dlerror();
    throw LoadError("cannot load the compiled controller '" + path + "': " + (why ? why : "unknown error") +
                    "; build it from the C export with cc -shared -fPIC -O2 -o " + path + " " + name +
                    ".c -lm");
  }
  init_ = reinterpret_cast<StateFn>(symbol("_init"));
  reset_ = reinterpret_cast<StateFn>(symbol("_reset"));
  step_ = reinterpret_cast<StepFn>(symbol("_step"));
  const auto state_size = reinterpret_cast<unsigned long (*)()>(symbol("_state_size"));
  const auto dimensions =
      reinterpret_cast<void (*)(unsigned *, unsigned *, unsigned *)>(symbol("_dimensions"));
  const auto metadata = reinterpret_cast<const char *(*)()>(symbol("_metadata"));
  const unsigned long bytes = state_size();
  if (bytes == 0 || bytes > kMaxStateBytes)
    throw LoadError("'" + path + "': " + name + "_state_size() says " + std::to_string(bytes) +
                    " bytes, which no C export of aidrl has; is it one?");
  dimensions(&dims_.n_state, &dims_.n_output, &dims_.n_input);
  const char *text = metadata();
  metadata_ = text != nullptr ? text : "";
  const std::size_t words = (bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
  state_ = std::make_unique<std::max_align_t[]>(words);
  x_.resize(dims_.n_state);
  y_.resize(dims_.n_output);
  r_.resize(dims_.n_output);
  u_.resize(dims_.n_input);
  init_(state_.get());
}

CompiledController::CompiledController(const std::string &path, const std::string &name,
                                       const Dimensions &expected)
    : CompiledController(path, name) {
  if (!(dims_ == expected))
    throw DimensionError(
        "the compiled controller '" + path + "' (export '" + name + "') was built for " + describe(dims_) +
        ", but " + describe(expected) +
        " are expected: export the controller of this plant's manifest and compile it again");
}

CompiledController::~CompiledController() = default;

void *CompiledController::symbol(const std::string &suffix) const {
  const std::string full = name_ + suffix;
  void *f = dlsym(handle_.get(), full.c_str());
  if (f == nullptr)
    throw LoadError("'" + path_ + "' has no function " + full + ": is it the C export named '" + name_ +
                    "'? Give the name the export was written with (aidrl export --name)");
  return f;
}

std::string CompiledController::metadata_value(const std::string &key) const {
  const std::string prefix = key + ": ";
  for (std::size_t at = 0; at < metadata_.size();) {
    std::size_t end = metadata_.find('\n', at);
    if (end == std::string::npos) end = metadata_.size();
    if (metadata_.compare(at, prefix.size(), prefix) == 0)
      return metadata_.substr(at + prefix.size(), end - at - prefix.size());
    at = end + 1;
  }
  return "";
}

double CompiledController::sample_time_s() const {
  const std::string text = metadata_value("sample_time_s");
  char *end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return text.empty() || *end != '\0' ? 0.0 : v;
}

void CompiledController::reset() { reset_(state_.get()); }

void CompiledController::step(const double *x, const double *y, const double *r, double *u) {
  for (unsigned i = 0; i < dims_.n_state; ++i) x_[i] = static_cast<float>(x[i]);
  for (unsigned j = 0; j < dims_.n_output; ++j) {
    y_[j] = static_cast<float>(y[j]);
    r_[j] = static_cast<float>(r[j]);
  }
  step_(state_.get(), x_.data(), y_.data(), r_.data(), u_.data());
  for (unsigned k = 0; k < dims_.n_input; ++k) u[k] = static_cast<double>(u_[k]);
}

}  // namespace aidrl::compiled_controller
