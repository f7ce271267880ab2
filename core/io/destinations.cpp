// prismesh — output destinations checked up front.
#include "core/io/destinations.h"

#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "core/errors.h"

namespace prismesh {
namespace {

// One file as the file system sees it: its directory resolved, and its inode when it exists.
struct Identity {
  std::string resolved;
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  bool same(const Identity& o) const {
    return resolved == o.resolved || (exists && o.exists && dev == o.dev && ino == o.ino);
  }
};

std::string directory_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string name_of(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

Identity identity(const std::string& path) {
  Identity id;
  char buf[PATH_MAX];
  const std::string dir = directory_of(path);
  id.resolved = (::realpath(dir.c_str(), buf) ? std::string(buf) : dir) + "/" + name_of(path);
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) id.exists = true, id.dev = st.st_dev, id.ino = st.st_ino;
  return id;
}

void check_writable(const Destination& d) {
  auto fail = [&](const std::string& what) { throw InputError(d.option, d.path + ": " + what); };
  if (d.path.empty()) throw InputError(d.option, "empty file name for the " + d.role);
  const std::string name = name_of(d.path), dir = directory_of(d.path);
  if (name.empty() || name == "." || name == "..") fail("not a file name");
  struct stat st;
  if (::stat(dir.c_str(), &st) != 0)
    fail("cannot write into " + dir + " (" + std::strerror(errno) + ")");
  if (!S_ISDIR(st.st_mode)) fail("cannot write into " + dir + " (not a directory)");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    fail("cannot write into " + dir + " (" + std::strerror(errno) + ")");
  const long name_max = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  if (name_max > 0 && static_cast<long>(name.size()) > name_max)
    fail("file name longer than " + std::to_string(name_max) + " bytes");
  if (::stat(d.path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail("is a directory");
    if (!S_ISREG(st.st_mode)) fail("exists and is not a regular file (a device, pipe or socket)");
  }
}

}  // namespace

void check_destinations(const std::vector<Destination>& outputs,
                        const std::vector<Source>& inputs) {
  std::vector<Identity> out_ids, in_ids;
  for (const Source& s : inputs) in_ids.push_back(identity(s.path));
  for (size_t i = 0; i < outputs.size(); ++i) {
    const Destination& d = outputs[i];
    check_writable(d);
    const Identity id = identity(d.path);
    for (size_t k = 0; k < inputs.size(); ++k)
      if (id.same(in_ids[k]))
        throw InputError(d.option, d.path + ": the " + d.role + " would overwrite the " +
                                       inputs[k].role + " " + inputs[k].path);
    for (size_t k = 0; k < i; ++k)
      if (id.same(out_ids[k]))
        throw InputError(d.option, d.path + ": the " + d.role + " is also the " + outputs[k].role +
                                       " (" + outputs[k].path + ", " + outputs[k].option + ")");
    out_ids.push_back(id);
  }
}

}  // namespace prismesh
