// prismesh — files written under a temporary name beside their final one and renamed into place
// on commit(), so a failed or interrupted run never leaves a half-written file under the real
// name. The temporary is "DIR/.prismesh-PID-K.tmp": short (a final name near NAME_MAX still
// works), hidden, removed when commit() is not reached and on SIGINT/SIGTERM/SIGHUP
// (interrupt.h).
#pragma once
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "core/io/interrupt.h"

namespace prismesh {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ofstream& stream() { return out_; }
  void commit();  // close(), then rename
  void close();   // flushes, checks for write errors, closes (the temporary stays until commit)
  const std::string& path() const { return path_; }
  const std::string& temporary() const { return tmp_; }
  void placed() { done_ = true; }  // renamed into place by StagedFiles

 private:
  std::string path_, tmp_;
  InterruptCleanup cleanup_;
  std::ofstream out_;
  bool closed_ = false, done_ = false;
};

// Files written together and renamed together: none appears under its real name unless every
// one was written, and a failed rename puts back every file the set had replaced (the caller
// may write them while it decides whether to keep them).
class StagedFiles {
 public:
  AtomicFile& add(const std::string& path);
  bool empty() const { return files_.empty(); }
  std::vector<std::string> paths() const;
  // Closes all (any write error throws, nothing renamed), then renames all; on a failure the
  // previous files at those names are as they were.
  void commit();

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

}  // namespace prismesh
