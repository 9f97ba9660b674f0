#include "registry.hpp"

#include <mutex>
#include <unordered_map>

namespace aidrl::capi {

namespace {

struct Registry {
  std::mutex mutex;
  std::unordered_map<uint64_t, std::shared_ptr<Handle>> handles;
  uint64_t next_id = 1;

  // Sessions still open when the library unloads (MATLAB's unloadlibrary,
  // process exit) are closed here, so a real device is left safe.
  ~Registry() {
    std::unordered_map<uint64_t, std::shared_ptr<Handle>> left;
    {
      std::lock_guard<std::mutex> lock(mutex);
      left.swap(handles);
    }
    left.clear();
  }
};

Registry &registry() {
  static Registry r;
  return r;
}

}  // namespace

uint64_t register_handle(std::shared_ptr<Handle> h) {
  Registry &r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const uint64_t id = r.next_id++;
  r.handles.emplace(id, std::move(h));
  return id;
}

std::shared_ptr<Handle> find_handle(uint64_t id) {
  if (id == 0) return nullptr;
  Registry &r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto it = r.handles.find(id);
  return it == r.handles.end() ? nullptr : it->second;
}

std::shared_ptr<Handle> unregister_handle(uint64_t id) {
  Registry &r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto it = r.handles.find(id);
  if (it == r.handles.end()) return nullptr;
  std::shared_ptr<Handle> h = std::move(it->second);
  r.handles.erase(it);
  return h;
}

ThreadError &thread_error() {
  static thread_local ThreadError e;
  return e;
}

}  // namespace aidrl::capi
