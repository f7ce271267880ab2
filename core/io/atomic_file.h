// prismesh — write to "<path>.tmp.<pid>" and rename on commit(), so a failed run never leaves a
// half-written file under the real name (the temporary is removed if commit() is not reached).
#pragma once
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace prismesh {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ofstream& stream() { return out_; }
  void commit();  // close(), then renames
  void close();   // flushes, checks for write errors, closes (the temporary stays until commit)

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool closed_ = false, done_ = false;
};

// Files written together and renamed together: none appears under its real name unless every
// one was written (and the caller may write them while it decides whether to keep them).
class StagedFiles {
 public:
  AtomicFile& add(const std::string& path);
  void commit();  // closes all (any write error throws, nothing renamed), then renames all

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

}  // namespace prismesh
