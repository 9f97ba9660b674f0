// A minimal aidrl_host over maps of values, for the SDK tests: enough to
// read parameters and to count log lines, nothing of the real host.
#ifndef AIDRL_TESTS_SDK_FAKE_HOST_HPP
#define AIDRL_TESTS_SDK_FAKE_HOST_HPP

#include <aidrl/plugin.h>

#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace sdk_test {

class FakeHost {
 public:
  FakeHost() {
    host_.struct_size = sizeof(aidrl_host);
    host_.abi_minor = AIDRL_ABI_MINOR;
    host_.ctx = this;
    host_.log = &log_cb;
    host_.param_real = &real_cb;
    host_.param_text = &text_cb;
    host_.param_list = &list_cb;
  }
  FakeHost(const FakeHost &) = delete;
  FakeHost &operator=(const FakeHost &) = delete;

  const aidrl_host *services() const { return &host_; }
  aidrl_host &raw() { return host_; }

  std::map<std::string, double> reals;
  std::map<std::string, std::string> texts;
  std::map<std::string, std::vector<double>> lists;
  std::vector<std::string> logged;
  int text_calls = 0, list_calls = 0;

 private:
  static FakeHost &self(void *ctx) { return *static_cast<FakeHost *>(ctx); }
  static void log_cb(void *ctx, int32_t, const char *message) { self(ctx).logged.emplace_back(message); }
  static aidrl_status real_cb(void *ctx, const char *name, double *value) {
    const auto it = self(ctx).reals.find(name);
    if (it == self(ctx).reals.end()) return AIDRL_E_DISCARD;
    *value = it->second;
    return AIDRL_OK;
  }
  static aidrl_status text_cb(void *ctx, const char *name, char *buf, uint32_t cap, uint32_t *needed) {
    ++self(ctx).text_calls;
    const auto it = self(ctx).texts.find(name);
    if (it == self(ctx).texts.end()) return AIDRL_E_DISCARD;
    const std::string &t = it->second;
    *needed = static_cast<uint32_t>(t.size());
    if (t.size() + 1 > cap) return AIDRL_INCOMPLETE;
    std::memcpy(buf, t.c_str(), t.size() + 1);
    return AIDRL_OK;
  }
  static aidrl_status list_cb(void *ctx, const char *name, double *values, uint32_t cap, uint32_t *count) {
    ++self(ctx).list_calls;
    const auto it = self(ctx).lists.find(name);
    if (it == self(ctx).lists.end()) return AIDRL_E_DISCARD;
    const std::vector<double> &l = it->second;
    *count = static_cast<uint32_t>(l.size());
    if (l.size() > cap) return AIDRL_INCOMPLETE;
    for (std::size_t i = 0; i < l.size(); ++i) values[i] = l[i];
    return AIDRL_OK;
  }
  aidrl_host host_{};
};

}  // namespace sdk_test

#endif  // AIDRL_TESTS_SDK_FAKE_HOST_HPP
