// The one thread pool of the project: workers take the next index from a shared counter as they
// finish one, so uneven tasks balance themselves and indices are handed out in increasing order.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace brdf::util {

/// `requested` threads (0: every core), at most `tasks` and at least 1.
inline unsigned thread_count(unsigned requested, std::size_t tasks = SIZE_MAX) {
  const unsigned t = requested != 0 ? requested : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(t, tasks)));
}

/// Runs worker() on `threads` new threads and joins them; while_running, if given, runs on the
/// calling thread meanwhile (a progress line).
template <class Worker>
void run_workers(unsigned threads, Worker worker, const std::function<void()>& while_running = {}) {
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < std::max(1u, threads); ++t) pool.emplace_back(worker);
  if (while_running) while_running();
  for (auto& t : pool) t.join();
}

/// f(k) for every k in [0, count), on thread_count(threads, count) threads. The first exception
/// stops the hand-out and is rethrown here once every thread has finished.
template <class F>
void parallel_for(std::size_t count, unsigned threads, F f) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex mu;
  run_workers(thread_count(threads, count), [&] {
    for (std::size_t k; (k = next++) < count;) {
      try {
        f(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        next = count;
      }
    }
  });
  if (error) std::rethrow_exception(error);
}

}  // namespace brdf::util
