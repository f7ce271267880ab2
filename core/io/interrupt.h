// prismesh — what a run leaves when it is interrupted: nothing. On SIGINT, SIGTERM or SIGHUP the
// temporaries of files being written are removed, then the process ends by that signal (TetGen's
// workers die with it: apps/tetgen_worker.cpp). While a set of files is being renamed into place
// a signal waits until the renames are done, so outputs are all new or all old, never mixed.
#pragma once
#include <string>

namespace prismesh {

// Installs the handlers (the prismesh executable, at start).
void install_interrupt_cleanup();

// A temporary file removed if a signal ends the run while it exists.
class InterruptCleanup {
 public:
  explicit InterruptCleanup(const std::string& path);
  ~InterruptCleanup();
  InterruptCleanup(const InterruptCleanup&) = delete;
  InterruptCleanup& operator=(const InterruptCleanup&) = delete;

 private:
  int slot_;
};

// Defers the handlers' work for its lifetime (the renames of StagedFiles::commit); a signal that
// came meanwhile is acted on when it ends.
class DeferSignals {
 public:
  DeferSignals();
  ~DeferSignals();
  DeferSignals(const DeferSignals&) = delete;
  DeferSignals& operator=(const DeferSignals&) = delete;
};

}  // namespace prismesh
