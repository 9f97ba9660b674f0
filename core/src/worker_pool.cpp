#include "worker_pool.hpp"

#include <algorithm>

namespace aidrl::detail {

unsigned WorkerPool::threads_for(unsigned requested, std::size_t tasks) {
  const unsigned wanted = requested ? requested : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<std::size_t>(wanted, std::max<std::size_t>(1, tasks)));
}

WorkerPool::WorkerPool(unsigned threads, std::size_t count, std::function<void(std::size_t)> task,
                       std::function<bool()> stop_requested)
    : count_(count), task_(std::move(task)), stop_requested_(std::move(stop_requested)) {
  for (unsigned j = 0; j < threads; ++j) threads_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() { join(); }

void WorkerPool::join() {
  for (std::thread &t : threads_)
    if (t.joinable()) t.join();
  threads_.clear();
}

void WorkerPool::work() {
  for (;;) {
    const std::size_t k = next_++;
    if (k >= count_ || stop_requested_()) return;
    task_(k);
  }
}

}  // namespace aidrl::detail
