// prismesh — a small parallel loop for the stages that scale with the mesh. Work is split into
// a fixed number of chunks that does not depend on the thread count, and results are combined
// in chunk order, so output is identical for any number of threads.
#pragma once
#include <cstddef>
#include <functional>

namespace prismesh {

// Threads used: PRISMESH_THREADS if set (>= 1), else the hardware's count; less the cores that
// CoreReservations hold (at least 1).
int thread_count();
// The cores: PRISMESH_THREADS if set (>= 1), else the hardware's count, held or not.
int core_count();
// While one exists, a core is kept for work outside this process's loops (TetGen's worker
// process): the parallel loops use one thread fewer, so that work is not time-sliced.
class CoreReservation {
 public:
  CoreReservation();
  ~CoreReservation();
  CoreReservation(const CoreReservation&) = delete;
  CoreReservation& operator=(const CoreReservation&) = delete;
};
// Runs fn(i) for every i in [0, n), on up to thread_count() threads; each call must write only
// its own results. The first exception thrown is rethrown once all threads have stopped.
void parallel_for(size_t n, const std::function<void(size_t)>& fn);
// The same over [0, n) cut into ranges of `chunk`: fn(k, begin, end) for range k.
void parallel_ranges(size_t n, size_t chunk, const std::function<void(size_t, size_t, size_t)>& fn);
// The number of ranges parallel_ranges(n, chunk, ...) makes (to size per-range results).
inline size_t range_count(size_t n, size_t chunk) { return (n + chunk - 1) / chunk; }

}  // namespace prismesh
