#pragma once
// The CPU renderers' thread pool: items 0..count-1 handed out in order to
// `threads` threads (the caller's included), each with its own Worker built
// in place from `args` (a Field clone, scratch, stats; never moved, so it may
// point into itself). An item's result may depend only on
// the item, so the output is the same for any thread count.
#include <algorithm>
#include <atomic>
#include <optional>
#include <thread>
#include <vector>

namespace csg::render {

// 0 threads: one per core; never more threads than items. Returns the
// workers (those of threads that ran), for their stats.
template <class Worker, class RunItem, class... Args>
std::vector<std::optional<Worker>> run_on_threads(int count, unsigned threads, RunItem run, Args&... args) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::max(1u, std::min(threads, static_cast<unsigned>(std::max(count, 1))));
  std::atomic<int> next{0};
  std::vector<std::optional<Worker>> workers(threads);
  auto work = [&](unsigned id) {
    Worker& w = workers[id].emplace(args...);
    for (int k = next++; k < count; k = next++) run(w, k);
  };
  std::vector<std::thread> pool;
  for (unsigned id = 1; id < threads; ++id) pool.emplace_back(work, id);
  work(0);
  for (std::thread& t : pool) t.join();
  return workers;
}

}  // namespace csg::render
