// prismesh — atomic file writes.
#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/errors.h"

namespace prismesh {
namespace {

std::string directory_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// A fresh hidden name in the directory of `path`.
std::string temporary_beside(const std::string& path, const char* kind) {
  static std::atomic<long> counter{0};
  const std::string dir = directory_of(path);
  return (dir == "/" ? "" : dir) + "/.prismesh-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter++) + "." + kind;
}

// Exclusive locks on the directories of a set of files: two runs that commit into the same
// directory rename their sets one after the other, not interleaved. A directory is known by its
// inode ("." and "sub/.." are one, and a second lock on it would wait for the first), and the
// locks are taken in inode order, so two runs never wait for each other's.
class DirectoryLocks {
 public:
  explicit DirectoryLocks(const std::vector<std::string>& dirs) {
    struct Dir {
      dev_t dev;
      ino_t ino;
      int fd;
    };
    std::vector<Dir> open;
    for (const auto& d : dirs) {
      const int fd = ::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      struct stat st;
      if (fd < 0) continue;  // the rename names the problem
      if (::fstat(fd, &st) != 0) {
        ::close(fd);
        continue;
      }
      open.push_back({st.st_dev, st.st_ino, fd});
    }
    std::sort(open.begin(), open.end(), [](const Dir& a, const Dir& b) {
      return a.dev != b.dev ? a.dev < b.dev : a.ino < b.ino;
    });
    for (size_t i = 0; i < open.size(); ++i) {
      if (i > 0 && open[i].dev == open[i - 1].dev && open[i].ino == open[i - 1].ino) {
        ::close(open[i].fd);
        continue;
      }
      while (::flock(open[i].fd, LOCK_EX) != 0 && errno == EINTR) {
      }
      fds_.push_back(open[i].fd);
    }
  }
  ~DirectoryLocks() {
    for (int fd : fds_) ::close(fd);
  }

 private:
  std::vector<int> fds_;
};

// What is at a final name: nothing, a file (or a link) the set may replace, or something else.
enum class AtName { nothing, file, other };
AtName at_name(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) return AtName::nothing;
  return S_ISREG(st.st_mode) || S_ISLNK(st.st_mode) ? AtName::file : AtName::other;
}

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(temporary_beside(path_, "tmp")), cleanup_(tmp_) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_)
    throw InputError(path_, std::string("cannot open for writing (") + std::strerror(errno) + ")");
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
  if (!ok || out_.fail()) {
    std::remove(tmp_.c_str());
    done_ = true;
    throw InputError(path_, "write failed (disk full or not writable)");
  }
}

void AtomicFile::commit() {
  close();
  DeferSignals defer;
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp_.c_str());
    done_ = true;
    throw InputError(path_, "write failed (cannot rename the temporary into place: " + why + ")");
  }
  done_ = true;
}

AtomicFile& StagedFiles::add(const std::string& path) {
  files_.push_back(std::make_unique<AtomicFile>(path));
  return *files_.back();
}

std::vector<std::string> StagedFiles::paths() const {
  std::vector<std::string> p;
  for (const auto& f : files_) p.push_back(f->path());
  return p;
}

// Each previous file is first kept under a second name (a hard link, or moved where the file
// system has none), then the new ones are renamed over them; a failure renames the kept ones
// back and removes the new ones that had none, so every name is as it was.
void StagedFiles::commit() {
  for (auto& f : files_) f->close();
  std::vector<std::string> dirs;
  for (const auto& f : files_) dirs.push_back(directory_of(f->path()));
  DirectoryLocks locks(dirs);  // a signal while waiting for another run's commit still ends this
  DeferSignals defer;
  const size_t n = files_.size();
  std::vector<std::string> kept(n);
  std::vector<bool> moved(n, false);
  size_t placed = 0;
  auto undo = [&] {
    for (size_t i = 0; i < n; ++i) {
      const char* path = files_[i]->path().c_str();
      if (i < placed) {
        if (!kept[i].empty())
          std::rename(kept[i].c_str(), path);
        else
          std::remove(path);
      } else if (!kept[i].empty()) {
        if (moved[i])
          std::rename(kept[i].c_str(), path);
        else
          std::remove(kept[i].c_str());
      }
    }
  };
  for (size_t i = 0; i < n; ++i) {
    const std::string& path = files_[i]->path();
    const AtName at = at_name(path);
    if (at == AtName::nothing) continue;
    if (at == AtName::other) {
      undo();
      throw InputError(path,
                       "write failed (a directory or device is in the way); no output was "
                       "changed");
    }
    kept[i] = temporary_beside(path, "old");
    if (::link(path.c_str(), kept[i].c_str()) == 0) continue;
    if (std::rename(path.c_str(), kept[i].c_str()) == 0) {
      moved[i] = true;
      continue;
    }
    const std::string why = std::strerror(errno);
    kept[i].clear();
    undo();
    throw InputError(
        path, "write failed (cannot keep the previous file while replacing it: " + why + ")");
  }
  for (; placed < n; ++placed) {
    AtomicFile& f = *files_[placed];
    if (std::rename(f.temporary().c_str(), f.path().c_str()) != 0) {
      const std::string why = std::strerror(errno);
      undo();
      throw InputError(f.path(), "write failed (cannot rename the temporary into place: " + why +
                                     "); no output was changed");
    }
    f.placed();
  }
  for (const auto& k : kept)
    if (!k.empty()) std::remove(k.c_str());
  files_.clear();
}

}  // namespace prismesh
