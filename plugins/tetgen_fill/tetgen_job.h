// prismesh — TetGen in a worker process (build/bin/prismesh-tetgen, next to the executable).
// A process of its own can be stopped: the fill starts TetGen ahead, before the stages that may
// still change the envelope, and kills it when they did. TetGen crashing or running out of memory
// ends the worker, not the run, and its stdout chatter stays out of ours. While it runs it holds
// a core (CoreReservation): TetGen is the longest task, and sharing its core would lengthen it.
#pragma once
#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/parallel.h"
#include "plugins/tetgen_fill/tetgen_call.h"

namespace prismesh {

// A running worker seen from outside, for the fill's progress line: TetGen's last phase line in
// the worker's log ("Refining mesh...") and the worker's memory. It keeps a descriptor of the
// log of its own, so it may outlive the job. A part on another MPI rank shows only that rank.
class WorkerWatch {
 public:
  WorkerWatch(pid_t pid, int log_fd);
  explicit WorkerWatch(int rank) : pid_(-1), log_fd_(-1), rank_(rank) {}
  ~WorkerWatch();
  WorkerWatch(const WorkerWatch&) = delete;
  WorkerWatch& operator=(const WorkerWatch&) = delete;
  // TetGen's phase ("refining mesh"), or "" before its first; "on rank N" for another rank's.
  std::string phase() const;
  // The worker's resident memory, MiB; 0 once it has ended (and on another rank).
  double memory_mb() const;
  // Whether the part runs on another rank (its end is not seen here).
  bool remote() const { return rank_ > 0; }

 private:
  pid_t pid_;
  int log_fd_;
  int rank_ = 0;
};

// TetGen's worker process on an input file (tetgen_job.cpp's layout, in a memory file the
// caller keeps): its stdout to a log file, its mesh to an output file.
class WorkerProcess {
 public:
  explicit WorkerProcess(int input_fd);
  ~WorkerProcess();  // kills it if it still runs
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;
  // Whether it has ended, waiting for that if `wait`; then status() is waitpid's.
  bool ended(bool wait);
  int status() const { return status_; }
  pid_t pid() const { return pid_; }
  int output_fd() const { return out_fd_; }
  int log_fd() const { return log_fd_; }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  int out_fd_ = -1, log_fd_ = -1;
};

// The input as the worker reads it, in a new memory file; a file's bytes; bytes as a file.
int input_file(const TetgenInput& in);
std::vector<char> file_bytes(int fd);
int bytes_file(const std::vector<char>& bytes, const char* name);

// One part's TetGen: in a worker process here, or on MPI rank `rank` (core/ranks.h), which runs
// it in a worker process of its own (part_server.h). The same input gives the same mesh on
// either.
class TetgenJob {
 public:
  explicit TetgenJob(const TetgenInput& in, int rank = 0);  // starts the worker on `in`
  ~TetgenJob();  // kills a worker not finished (asks its rank to)
  TetgenJob(const TetgenJob&) = delete;
  TetgenJob& operator=(const TetgenJob&) = delete;

  // Waits for the worker: its mesh, or GeometryError with TetGen's reason (or the worker's end).
  TetgenOutput finish();
  double tetgen_seconds() const { return tetgen_s_; }  // TetGen's own call, in the worker
  double worker_peak_mb() const { return peak_mb_; }   // its own high-water mark (VmHWM)
  int rank() const { return rank_; }
  pid_t worker() const { return local_ ? local_->pid() : -1; }  // a local one, until finished
  bool running() const { return local_ || remote_; }            // until finished
  // Its worker died of SIGKILL: the kernel's out-of-memory killer, most often (or a user).
  bool killed() const { return killed_; }
  std::shared_ptr<WorkerWatch> watch() const;  // until finished

 private:
  void check_status(int status);  // the worker's end (waitpid's): throws unless it exited 0

  int rank_ = 0;
  std::unique_ptr<WorkerProcess> local_;
  std::uint64_t id_ = 0;  // on another rank: the job's id there
  bool remote_ = false;
  double tetgen_s_ = 0, peak_mb_ = 0;
  bool killed_ = false;
  std::unique_ptr<CoreReservation> core_;  // TetGen's core, while a local worker runs
};

// The worker's side (apps/tetgen_worker.cpp): reads the input from fd `in`, runs TetGen, writes
// the mesh or the failure to fd `out`.
int tetgen_worker(int in, int out);

}  // namespace prismesh
