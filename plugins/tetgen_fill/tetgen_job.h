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

// A running worker seen from outside, for the fill's progress line: TetGen's last phase line in
// the worker's log ("Refining mesh...") and the worker's memory. It keeps a descriptor of the
// log of its own, so it may outlive the job.
class WorkerWatch {
 public:
  WorkerWatch(pid_t pid, int log_fd);
  ~WorkerWatch();
  WorkerWatch(const WorkerWatch&) = delete;
  WorkerWatch& operator=(const WorkerWatch&) = delete;
  // TetGen's phase ("refining mesh"), or "" before its first.
  std::string phase() const;
  // The worker's resident memory, MiB; 0 once it has ended.
  double memory_mb() const;

 private:
  pid_t pid_;
  int log_fd_;
};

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
  // Its worker died of SIGKILL: the kernel's out-of-memory killer, most often (or a user).
  bool killed() const { return killed_; }
  std::shared_ptr<WorkerWatch> watch() const;  // until finished

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1, log_fd_ = -1;  // TetGen's mesh; its stdout, the phases it prints
  double tetgen_s_ = 0, peak_mb_ = 0;
  bool killed_ = false;
  std::unique_ptr<CoreReservation> core_;  // TetGen's core, while the worker runs
};

// The worker's side (apps/tetgen_worker.cpp): reads the input from fd `in`, runs TetGen, writes
// the mesh or the failure to fd `out`.
int tetgen_worker(int in, int out);

}  // namespace prismesh
