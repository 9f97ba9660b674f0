// aidrl_open_file, aidrl_open_text, aidrl_close and the plant's sizes.
#include "guard.hpp"

#include <aidrl/core/manifest.hpp>

#include <filesystem>

namespace aidrl::capi {

namespace {

int32_t open_session(const char *fn, Manifest (*make)(const char *, const char *), const char *a,
                     const char *b, uint64_t *out_handle) noexcept {
  if (out_handle == nullptr) return record_thread_error(AIDRL_E_INVALID_ARG, fn, "out_handle is NULL");
  *out_handle = 0;
  try {
    auto h = std::make_shared<Handle>();
    SessionOptions options;
    options.logger = &h->logger;
    options.stop = &h->stop;
    h->session = std::make_unique<Session>(make(a, b), options);
    if (h->session->learner() != nullptr) {
      h->trainer = std::make_unique<Trainer>(*h->session, "");  // "": nothing written to disk
      h->publish(h->trainer->progress());
    }
    *out_handle = register_handle(std::move(h));
    return record_thread_error(AIDRL_OK, fn, "");
  } catch (...) {
    std::string message;
    const int32_t status = status_of_current_exception(message);
    return record_thread_error(status, fn, message);
  }
}

Manifest from_file(const char *path, const char *) {
  if (path == nullptr || *path == '\0') throw ApiError(AIDRL_E_INVALID_ARG, "manifest_path is NULL or empty");
  return Manifest::load(path);
}

Manifest from_text(const char *text, const char *base_dir) {
  if (text == nullptr) throw ApiError(AIDRL_E_INVALID_ARG, "manifest_text is NULL");
  const std::string dir = base_dir != nullptr && *base_dir != '\0'
                              ? std::filesystem::absolute(base_dir).string()
                              : std::filesystem::current_path().string();
  return Manifest::parse(text, "<manifest text>", dir);
}

}  // namespace

}  // namespace aidrl::capi

using namespace aidrl::capi;

extern "C" {

int32_t aidrl_open_file(const char *manifest_path, uint64_t *out_handle) {
  return open_session("aidrl_open_file", from_file, manifest_path, nullptr, out_handle);
}

int32_t aidrl_open_text(const char *manifest_text, const char *base_dir, uint64_t *out_handle) {
  return open_session("aidrl_open_text", from_text, manifest_text, base_dir, out_handle);
}

int32_t aidrl_close(uint64_t handle) {
  if (handle == 0) return AIDRL_OK;
  std::shared_ptr<Handle> h;
  try {
    h = unregister_handle(handle);
  } catch (...) {
    return record_thread_error(AIDRL_E_NOMEM, "aidrl_close", "out of memory");
  }
  if (!h) return invalid_handle("aidrl_close", handle);
  // A call running on another thread holds its own reference; stop it at its
  // next update, and let the last reference destroy the session.
  h->stop.store(true);
  try {
    std::lock_guard<std::mutex> lock(h->call_mutex);
    h->trainer.reset();
    h->session.reset();
  } catch (...) {
    // Destroying instances does not throw by contract; a failed lock leaves
    // the destruction to the last reference.
  }
  return AIDRL_OK;
}

int32_t aidrl_sizes(uint64_t handle, uint32_t *n_state, uint32_t *n_output, uint32_t *n_input) {
  return with_handle("aidrl_sizes", handle, [&](Handle &h) {
    const aidrl::PlantInfo &info = h.session->plant().info();
    if (n_state != nullptr) *n_state = info.n_state;
    if (n_output != nullptr) *n_output = info.n_output;
    if (n_input != nullptr) *n_input = info.n_input;
    return AIDRL_OK;
  });
}

int32_t aidrl_sample_time(uint64_t handle, double *seconds) {
  return with_handle("aidrl_sample_time", handle, [&](Handle &h) {
    if (seconds == nullptr) throw ApiError(AIDRL_E_INVALID_ARG, "seconds is NULL");
    *seconds = h.session->plant().info().sample_time_s;
    return AIDRL_OK;
  });
}

int32_t aidrl_input_bounds(uint64_t handle, uint32_t k, double *input_min, double *input_max) {
  return with_handle("aidrl_input_bounds", handle, [&](Handle &h) {
    const aidrl::PlantInfo &info = h.session->plant().info();
    if (k >= info.n_input)
      throw ApiError(AIDRL_E_INVALID_ARG, "input " + std::to_string(k) + " out of range: the plant has " +
                                              std::to_string(info.n_input) + " input(s)");
    if (input_min != nullptr) *input_min = info.input_min[k];
    if (input_max != nullptr) *input_max = info.input_max[k];
    return AIDRL_OK;
  });
}

}  // extern "C"
