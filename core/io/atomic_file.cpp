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
    if (!closed_) out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::close() {
  if (closed_) return;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  closed_ = true;
  if (!ok) {
    std::remove(tmp_.c_str());
    done_ = true;
    throw InputError(path_, "write failed (disk full or not writable)");
  }
}

void AtomicFile::commit() {
  close();
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    done_ = true;
    throw InputError(path_, "write failed (cannot rename the temporary into place)");
  }
  done_ = true;
}

AtomicFile& StagedFiles::add(const std::string& path) {
  files_.push_back(std::make_unique<AtomicFile>(path));
  return *files_.back();
}

void StagedFiles::commit() {
  for (auto& f : files_) f->close();
  for (auto& f : files_) f->commit();
  files_.clear();
}

}  // namespace prismesh
