// prismesh — atomic file writes.
#include "core/io/atomic_file.h"

#include <unistd.h>

#include <cstdio>

#include "core/errors.h"

namespace prismesh {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_, "cannot open for writing");
}

AtomicFile::~AtomicFile() {
  if (!done_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    done_ = true;
    throw InputError(path_, "write failed (disk full or not writable)");
  }
  done_ = true;
}

}  // namespace prismesh
