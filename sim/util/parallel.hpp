// The one worker pool of brdfsim: a shared atomic counter hands out indices to a few
// std::threads, so long and short items balance themselves without a queue.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace brdf::util {

/// Calls f(k) once for every k in 0..count-1 on `threads` threads (0: every core; never more
/// threads than items). Indices are taken in increasing order as threads become free. If an
/// f throws, no new index is started, the others finish, and the first exception is rethrown
/// here. With one thread (or one item) f runs on the calling thread.
template <class F>
void parallel_for(std::size_t count, unsigned threads, F f) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, count));
  if (threads <= 1) {
    for (std::size_t k = 0; k < count; ++k) f(k);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first;
  std::mutex m;
  auto work = [&] {
    for (std::size_t k = next++; k < count && !failed; k = next++) {
      try {
        f(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(m);
        if (!first) first = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (first) std::rethrow_exception(first);
}

}  // namespace brdf::util
