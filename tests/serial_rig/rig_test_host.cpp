#include "rig_test_host.hpp"

#include <chrono>
#include <cstring>
#include <stdexcept>

namespace rig_test {

RigTestHost::RigTestHost(const aidrl_param_info *const *schema, uint32_t count) {
  for (uint32_t i = 0; i < count; ++i) {
    const aidrl_param_info &p = *schema[i];
    if (p.type == AIDRL_PARAM_STRING)
      texts_[p.name] = p.default_text != nullptr ? p.default_text : "";
    else if (p.type == AIDRL_PARAM_REAL || p.type == AIDRL_PARAM_INT || p.type == AIDRL_PARAM_BOOL)
      numbers_[p.name] = p.default_value;
  }
  host_.struct_size = sizeof(aidrl_host);
  host_.abi_minor = AIDRL_ABI_MINOR;
  host_.ctx = this;
  host_.log = &RigTestHost::on_log;
  host_.param_real = &RigTestHost::on_real;
  host_.param_text = &RigTestHost::on_text;
  host_.param_list = &RigTestHost::on_list;
  host_.monotonic_ns = &RigTestHost::on_clock;
  host_.stop_requested = &RigTestHost::on_stop;
}

RigTestHost &RigTestHost::set(const std::string &name, double value) {
  if (numbers_.count(name) == 0) throw std::invalid_argument("test host: no numeric parameter '" + name + "'");
  numbers_[name] = value;
  return *this;
}

RigTestHost &RigTestHost::set(const std::string &name, const std::string &text) {
  if (texts_.count(name) == 0) throw std::invalid_argument("test host: no string parameter '" + name + "'");
  texts_[name] = text;
  return *this;
}

bool RigTestHost::logged(const std::string &needle) const {
  for (const std::string &m : log_)
    if (m.find(needle) != std::string::npos) return true;
  return false;
}

std::string RigTestHost::log_text() const {
  std::string out;
  for (const std::string &m : log_) out += m + "\n";
  return out;
}

void RigTestHost::on_log(void *ctx, int32_t level, const char *message) {
  static const char *const names[] = {"DEBUG", "INFO", "WARNING", "ERROR"};
  const char *name = level >= 0 && level <= 3 ? names[level] : "?";
  static_cast<RigTestHost *>(ctx)->log_.push_back(std::string(name) + ": " + message);
}

aidrl_status RigTestHost::on_real(void *ctx, const char *name, double *value) {
  const auto &m = static_cast<RigTestHost *>(ctx)->numbers_;
  const auto it = m.find(name);
  if (it == m.end()) return AIDRL_E_DISCARD;  // plugin.h: a name without a value
  *value = it->second;
  return AIDRL_OK;
}

aidrl_status RigTestHost::on_text(void *ctx, const char *name, char *buf, uint32_t cap, uint32_t *needed) {
  const auto &m = static_cast<RigTestHost *>(ctx)->texts_;
  const auto it = m.find(name);
  if (it == m.end()) return AIDRL_E_DISCARD;
  const auto n = static_cast<uint32_t>(it->second.size());
  if (needed != nullptr) *needed = n;
  if (buf == nullptr || cap == 0) return AIDRL_INCOMPLETE;
  const uint32_t copy = n < cap - 1 ? n : cap - 1;
  std::memcpy(buf, it->second.data(), copy);
  buf[copy] = '\0';
  return copy < n ? AIDRL_INCOMPLETE : AIDRL_OK;
}

aidrl_status RigTestHost::on_list(void *, const char *, double *, uint32_t, uint32_t *) {
  return AIDRL_E_INVALID_ARG;  // serial_rig has no list parameters
}

int64_t RigTestHost::on_clock(void *) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int32_t RigTestHost::on_stop(void *ctx) { return static_cast<RigTestHost *>(ctx)->stop_ ? 1 : 0; }

}  // namespace rig_test
