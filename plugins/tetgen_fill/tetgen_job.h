// prismesh — TetGen in a worker process (build/bin/prismesh-tetgen, next to the executable).
// A process of its own can be stopped: the fill starts TetGen ahead, before the stages that may
// still change the envelope, and kills it when they did. TetGen crashing or running out of memory
// ends the worker, not the run, and its stdout chatter stays out of ours. While it runs it holds
// a core (CoreReservation): TetGen is the longest task, and sharing its core would lengthen it.
#pragma once
#include <sys/types.h>

#include <memory>
#include <string>

#include "core/parallel.h"
#include "plugins/tetgen_fill/tetgen_call.h"

namespace prismesh {

class TetgenJob {
 public:
  explicit TetgenJob(const TetgenInput& in);  // starts the worker on `in`
  ~TetgenJob();                               // kills a worker not finished
  TetgenJob(const TetgenJob&) = delete;
  TetgenJob& operator=(const TetgenJob&) = delete;

  // Waits for the worker: its mesh, or GeometryError with TetGen's reason (or the worker's end).
  TetgenOutput finish();
  double tetgen_seconds() const { return tetgen_s_; }  // TetGen's own call, in the worker
  double worker_peak_mb() const { return peak_mb_; }   // its own high-water mark (VmHWM)
  pid_t worker() const { return pid_; }                // until finished

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  double tetgen_s_ = 0, peak_mb_ = 0;
  std::unique_ptr<CoreReservation> core_;  // TetGen's core, while the worker runs
};

// The worker's side (apps/tetgen_worker.cpp): reads the input from fd `in`, runs TetGen, writes
// the mesh or the failure to fd `out`.
int tetgen_worker(int in, int out);

}  // namespace prismesh
