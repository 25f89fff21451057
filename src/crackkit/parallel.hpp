// One parallel loop for the fracture's independent steps (each cut triangle's
// re-triangulation, each part's pieces): tasks 0..n-1 handed out in order to
// `threads` workers (the caller is one of them, worker 0); task(i, worker). Results must be written per
// task and merged in task order afterwards, so the output is the same bits
// whatever the thread count. The first exception a task throws is rethrown
// once every worker has stopped.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace crackkit {

// 0: one worker per hardware thread.
inline unsigned worker_count(unsigned asked) {
  unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return asked == 0 ? hw : asked;
}

template <class Task>
void parallel_for(size_t n, unsigned threads, Task&& task) {
  threads = static_cast<unsigned>(std::min<size_t>(worker_count(threads), n));
  if (threads <= 1) {
    for (size_t i = 0; i < n; ++i) task(i, 0u);
    return;
  }
  std::atomic<size_t> next{0};
  std::exception_ptr failed;
  std::mutex m;
  auto work = [&](unsigned worker) {
    for (size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        task(i, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!failed) failed = std::current_exception();
        next = n;  // stop handing out tasks
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(work, k);
  work(0);
  for (auto& t : pool) t.join();
  if (failed) std::rethrow_exception(failed);
}

// The same, handing out the costliest tasks first (cost[i] an estimate), so
// that one big task does not start last and keep every other worker waiting.
template <class Task>
void parallel_for_costliest_first(const std::vector<size_t>& cost, unsigned threads, Task&& task) {
  std::vector<size_t> order(cost.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cost[a] > cost[b]; });
  parallel_for(order.size(), threads, [&](size_t i, unsigned worker) { task(order[i], worker); });
}

}  // namespace crackkit
