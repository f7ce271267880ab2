// prismesh — a small parallel loop for the stages that scale with the mesh. Work is split into
// a fixed number of chunks that does not depend on the thread count, and results are combined
// in chunk order, so output is identical for any number of threads.
#pragma once
#include <cstddef>
#include <functional>

namespace prismesh {

// Threads used: PRISMESH_THREADS if set (>= 1), else the hardware's count; 1 within a
// SerialScope.
int thread_count();
// While one exists, the parallel loops started on its thread run on that thread alone (for work
// done beside a single-threaded call that keeps the other cores busy).
class SerialScope {
 public:
  SerialScope();
  ~SerialScope();
  SerialScope(const SerialScope&) = delete;
  SerialScope& operator=(const SerialScope&) = delete;

 private:
  bool saved_;
};
// Runs fn(i) for every i in [0, n), on up to thread_count() threads; each call must write only
// its own results. The first exception thrown is rethrown once all threads have stopped.
void parallel_for(size_t n, const std::function<void(size_t)>& fn);
// The same over [0, n) cut into ranges of `chunk`: fn(k, begin, end) for range k.
void parallel_ranges(size_t n, size_t chunk, const std::function<void(size_t, size_t, size_t)>& fn);
// The number of ranges parallel_ranges(n, chunk, ...) makes (to size per-range results).
inline size_t range_count(size_t n, size_t chunk) { return (n + chunk - 1) / chunk; }

}  // namespace prismesh
