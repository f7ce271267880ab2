// prismesh — parallel loop.
#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace prismesh {
namespace {
std::atomic<int> reserved{0};
}  // namespace

CoreReservation::CoreReservation() { ++reserved; }
CoreReservation::~CoreReservation() { --reserved; }

int core_count() {
  int n = static_cast<int>(std::thread::hardware_concurrency());
  if (const char* s = std::getenv("PRISMESH_THREADS")) {
    const int t = std::atoi(s);
    if (t >= 1) n = t;
  }
  return std::max(1, n);
}

int thread_count() { return std::max(1, core_count() - reserved.load()); }

void parallel_for(size_t n, const std::function<void(size_t)>& fn) {
  const size_t threads = std::min<size_t>(static_cast<size_t>(thread_count()), n);
  if (threads <= 1) {
    for (size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (size_t i; (i = next++) < n;) {
      try {
        fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

void parallel_ranges(size_t n, size_t chunk,
                     const std::function<void(size_t, size_t, size_t)>& fn) {
  parallel_for(range_count(n, chunk),
               [&](size_t k) { fn(k, k * chunk, std::min(n, (k + 1) * chunk)); });
}

}  // namespace prismesh
