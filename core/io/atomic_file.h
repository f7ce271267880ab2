// prismesh — write to "<path>.tmp.<pid>" and rename on commit(), so a failed run never leaves a
// half-written file under the real name (the temporary is removed if commit() is not reached).
#pragma once
#include <fstream>
#include <string>

namespace prismesh {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ofstream& stream() { return out_; }
  void commit();  // flushes, checks for write errors, renames

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool done_ = false;
};

}  // namespace prismesh
