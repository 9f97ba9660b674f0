// A fixed pool of threads that work through the tasks 0..count-1 in order,
// each thread taking the next task when it is done with one. Tasks are
// independent; a task must not throw (an escaping exception terminates).
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace aidrl::detail {

class WorkerPool {
 public:
  /// The threads for `tasks` tasks when `requested` were asked for (0: one
  /// per core): never more threads than tasks, at least one.
  static unsigned threads_for(unsigned requested, std::size_t tasks);

  /// Starts `threads` threads running task(k) for k = 0, 1, ... count-1. A
  /// thread takes no further task once stop_requested() returns true.
  WorkerPool(unsigned threads, std::size_t count, std::function<void(std::size_t)> task,
             std::function<bool()> stop_requested);
  /// Joins the threads (each finishes the task it is in).
  ~WorkerPool();
  WorkerPool(const WorkerPool &) = delete;
  WorkerPool &operator=(const WorkerPool &) = delete;

  /// Waits for the threads to finish; the pool is then empty.
  void join();

 private:
  void work();

  std::size_t count_;
  std::function<void(std::size_t)> task_;
  std::function<bool()> stop_requested_;
  std::atomic<std::size_t> next_{0};
  std::vector<std::thread> threads_;
};

}  // namespace aidrl::detail
