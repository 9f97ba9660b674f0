#include "log_queue.hpp"

namespace aidrl::capi {

void LogQueue::log(int level, const std::string &source, const std::string &message) {
  if (level < min_level_.load()) return;
  std::string text = source.empty() ? message : source + ": " + message;
  aidrl_log_fn fn = nullptr;
  void *user = nullptr;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    fn = callback_;
    user = callback_user_;
    if (fn == nullptr) {
      if (queue_.size() >= kCapacity) {
        queue_.pop_front();
        ++dropped_;
      }
      queue_.push_back({static_cast<int32_t>(level), std::move(text)});
      return;
    }
  }
  // Outside the lock, so the callback may pop or log without deadlock.
  fn(user, static_cast<int32_t>(level), text.c_str());
}

bool LogQueue::pop(int32_t &level, std::string &text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (dropped_ > 0) {
    level = AIDRL_LOG_WARNING;
    text = "libaidrl: " + std::to_string(dropped_) +
           " older log message(s) dropped (the queue keeps the latest " + std::to_string(kCapacity) +
           "; poll aidrl_log_pop more often)";
    dropped_ = 0;
    return true;
  }
  if (queue_.empty()) return false;
  level = queue_.front().level;
  text = std::move(queue_.front().text);
  queue_.pop_front();
  return true;
}

void LogQueue::set_callback(aidrl_log_fn fn, void *user) {
  std::lock_guard<std::mutex> lock(mutex_);
  callback_ = fn;
  callback_user_ = user;
}

}  // namespace aidrl::capi
