// prismesh — the TetGen worker process and what passes between it and the fill: the input and
// the output each in an anonymous memory file (memfd), so neither side can block the other; the
// worker is the same build on the same machine, so values pass in native layout.
#include "plugins/tetgen_fill/tetgen_job.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "core/errors.h"
#include "core/ranks.h"

extern char** environ;

namespace prismesh {
namespace {

constexpr char input_magic[8] = "pmtgin1";
constexpr char output_magic[8] = "pmtgou3";  // 3: with the neighbours and the peak

// Writes straight to the file, each array as it stands: no copy of the mesh in between.
class Writer {
 public:
  explicit Writer(int fd) : fd_(fd) {}
  void bytes(const void* p, size_t n) {
    const char* c = static_cast<const char*>(p);
    size_t done = 0;
    while (done < n) {
      const ssize_t k = ::write(fd_, c + done, n - done);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0)
        throw GeometryError(std::string("TetGen worker: cannot write: ") + strerror(errno));
      done += static_cast<size_t>(k);
    }
  }
  template <class T>
  void put(const T& x) {
    bytes(&x, sizeof x);
  }
  template <class T>
  void array(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }

 private:
  int fd_;
};

// Reads the whole file through a mapping: the arrays are copied once, into their vectors.
class Reader {
 public:
  explicit Reader(int fd) {
    struct stat st;
    if (::fstat(fd, &st) != 0) throw GeometryError("TetGen worker: cannot read its data");
    size_ = static_cast<size_t>(st.st_size);
    if (size_ == 0) throw GeometryError("TetGen worker: its data is cut short");
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) throw GeometryError("TetGen worker: cannot read its data");
    b_ = static_cast<const char*>(p);
    mapped_ = true;
  }
  // Bytes received from another rank, read where they are.
  explicit Reader(const std::vector<char>& bytes) : b_(bytes.data()), size_(bytes.size()) {
    if (size_ == 0) throw GeometryError("TetGen worker: its data is cut short");
  }
  ~Reader() {
    if (mapped_) ::munmap(const_cast<char*>(b_), size_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  void bytes(void* p, size_t n) {
    if (n > size_ - at_) throw GeometryError("TetGen worker: its data is cut short");
    if (n == 0) return;  // an empty array's data() may be null, which memcpy must not get
    std::memcpy(p, b_ + at_, n);
    at_ += n;
  }
  template <class T>
  T get() {
    T x;
    bytes(&x, sizeof x);
    return x;
  }
  template <class T>
  void array(std::vector<T>& v) {
    const auto n = get<std::uint64_t>();
    if (n > (size_ - at_) / sizeof(T)) throw GeometryError("TetGen worker: its data is cut short");
    v.resize(n);
    bytes(v.data(), n * sizeof(T));
  }
  void magic(const char (&m)[8]) {
    char got[8];
    bytes(got, 8);
    if (std::memcmp(got, m, 8) != 0) throw GeometryError("TetGen worker: unexpected data");
  }

 private:
  const char* b_ = nullptr;
  size_t size_ = 0, at_ = 0;
  bool mapped_ = false;
};

// The worker's mesh (or its failure, thrown), with its TetGen seconds and high-water mark.
TetgenOutput read_mesh(Reader& r, double& tetgen_s, double& peak_mb) {
  r.magic(output_magic);
  const auto ok = r.get<std::int32_t>();
  tetgen_s = r.get<double>();
  peak_mb = r.get<double>();
  if (!ok) {
    std::vector<char> why;
    r.array(why);
    throw GeometryError(std::string(why.begin(), why.end()));
  }
  TetgenOutput out;
  r.array(out.new_points);
  r.array(out.tets);
  r.array(out.neighbours);
  return out;
}

// A memory figure of a process's status file, MiB (the file gives kB); 0 when it has none (the
// process has ended).
double status_mb(const std::string& path, const std::string& key) {
  std::ifstream status(path);
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(key.size())) / 1024;
  return 0;
}

// This process's own high-water mark, MiB (VmHWM). Not the rusage of its end: a child started
// by posix_spawn runs on its parent's memory until it execs, and the kernel keeps that larger
// mark as the child's ru_maxrss.
double own_peak_mb() { return status_mb("/proc/self/status", "VmHWM:"); }

int memory_file(const char* name) {
  const int fd = ::memfd_create(name, MFD_CLOEXEC);
  if (fd < 0) throw GeometryError(std::string("cannot create a memory file: ") + strerror(errno));
  return fd;
}

// prismesh-tetgen beside the running executable (all of build/bin).
std::string worker_path() {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) throw GeometryError("cannot locate the running executable to find prismesh-tetgen");
  std::string exe(buf.data(), static_cast<size_t>(n));
  const std::string path = exe.substr(0, exe.rfind('/') + 1) + "prismesh-tetgen";
  if (::access(path.c_str(), X_OK) != 0)
    throw GeometryError("TetGen's worker " + path + " is missing (it is built beside " + exe + ")");
  return path;
}

}  // namespace

int input_file(const TetgenInput& in) {
  const int fd = memory_file("prismesh-tetgen-input");
  try {
    Writer w(fd);
    w.bytes(input_magic, 8);
    w.array(in.points);
    w.array(in.target);
    w.array(in.triangles);
    w.array(in.holes);
    w.array(std::vector<char>(in.switches.begin(), in.switches.end()));
    w.array(in.plane_segments);
    w.array(in.plane_points);
    w.array(in.plane_holes);
  } catch (...) {
    ::close(fd);
    throw;
  }
  return fd;
}

std::vector<char> file_bytes(int fd) {
  struct stat st;
  if (::fstat(fd, &st) != 0) throw GeometryError("TetGen worker: cannot read its data");
  std::vector<char> b(static_cast<size_t>(st.st_size));
  for (size_t done = 0; done < b.size();) {
    const ssize_t k = ::pread(fd, b.data() + done, b.size() - done, static_cast<off_t>(done));
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) throw GeometryError("TetGen worker: cannot read its data");
    done += static_cast<size_t>(k);
  }
  return b;
}

int bytes_file(const std::vector<char>& bytes, const char* name) {
  const int fd = memory_file(name);
  try {
    Writer(fd).bytes(bytes.data(), bytes.size());
  } catch (...) {
    ::close(fd);
    throw;
  }
  return fd;
}

WorkerProcess::WorkerProcess(int in_fd) {
  out_fd_ = memory_file("prismesh-tetgen-output");
  log_fd_ = memory_file("prismesh-tetgen-log");
  const std::string path = worker_path();
  const std::string parent = std::to_string(::getpid());
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, in_fd, 0);
  posix_spawn_file_actions_adddup2(&fa, log_fd_, 1);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, out_fd_, 3);
  char* argv[] = {const_cast<char*>(path.c_str()), const_cast<char*>(parent.c_str()), nullptr};
  const int e = ::posix_spawn(&pid_, path.c_str(), &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (e != 0) {
    pid_ = -1;
    ::close(out_fd_), ::close(log_fd_);
    throw GeometryError("cannot start TetGen's worker " + path + ": " + strerror(e));
  }
}

WorkerProcess::~WorkerProcess() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ended(true);
  }
  if (out_fd_ >= 0) ::close(out_fd_);
  if (log_fd_ >= 0) ::close(log_fd_);
}

bool WorkerProcess::ended(bool wait) {
  if (pid_ <= 0) return true;
  for (;;) {
    const pid_t r = ::waitpid(pid_, &status_, wait ? 0 : WNOHANG);
    if (r == pid_) break;
    if (r == 0) return false;
    if (errno != EINTR) throw GeometryError("cannot wait for TetGen's worker");
  }
  pid_ = -1;
  return true;
}

namespace {
std::atomic<std::uint64_t> next_job_id{1};
}  // namespace

TetgenJob::TetgenJob(const TetgenInput& in, int rank) : rank_(rank) {
  const int in_fd = input_file(in);
  try {
    if (rank == 0) {
      local_ = std::make_unique<WorkerProcess>(in_fd);
      core_ = std::make_unique<CoreReservation>();
    } else {
      id_ = next_job_id++;
      const std::vector<char> bytes = file_bytes(in_fd);
      send_message(rank, job_tag(id_), id_, bytes.data(), bytes.size());
      remote_ = true;
    }
  } catch (...) {
    ::close(in_fd);
    throw;
  }
  ::close(in_fd);
}

// A part on another rank is cancelled there; its reply (the cancelled worker's end, or the
// mesh it had already sent) is received and dropped, so no message is left behind.
TetgenJob::~TetgenJob() {
  if (!remote_) return;
  try {
    send_message(rank_, cancel_tag, id_, nullptr, 0);
    receive_message(rank_, job_tag(id_));
  } catch (const Error&) {
  }
}

std::shared_ptr<WorkerWatch> TetgenJob::watch() const {
  if (!local_) return std::make_shared<WorkerWatch>(rank_);
  return std::make_shared<WorkerWatch>(local_->pid(), local_->log_fd());
}

WorkerWatch::WorkerWatch(pid_t pid, int log_fd) : pid_(pid), log_fd_(::dup(log_fd)) {}

WorkerWatch::~WorkerWatch() {
  if (log_fd_ >= 0) ::close(log_fd_);
}

// TetGen's phase lines start at the line's start and end in "...": the last of them in the
// log's tail.
std::string WorkerWatch::phase() const {
  if (remote()) return "on rank " + std::to_string(rank_);
  struct stat st;
  if (log_fd_ < 0 || ::fstat(log_fd_, &st) != 0 || st.st_size == 0) return "";
  const off_t n = std::min<off_t>(st.st_size, 4096);
  std::string tail(static_cast<size_t>(n), '\0');
  const ssize_t got = ::pread(log_fd_, tail.data(), tail.size(), st.st_size - n);
  if (got <= 0) return "";
  tail.resize(static_cast<size_t>(got));
  std::string found;
  for (size_t start = 0; start < tail.size();) {
    const size_t end = std::min(tail.find('\n', start), tail.size());
    std::string line = tail.substr(start, end - start);
    start = end + 1;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (line.size() > 3 && !std::isspace(static_cast<unsigned char>(line[0])) &&
        line.compare(line.size() - 3, 3, "...") == 0)
      found = line;
  }
  if (found.empty()) return "";
  found.resize(found.size() - 3);
  while (!found.empty() && found.back() == ' ') found.pop_back();
  if (!found.empty())
    found[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(found[0])));
  return found;
}

double WorkerWatch::memory_mb() const {
  if (remote()) return 0;
  return status_mb("/proc/" + std::to_string(pid_) + "/status", "VmRSS:");
}

TetgenOutput TetgenJob::finish() {
  if (!running()) throw GeometryError("TetGen's worker was already waited for");
  if (local_) {
    local_->ended(true);
    const std::unique_ptr<WorkerProcess> done = std::move(local_);
    core_.reset();
    check_status(done->status());
    Reader r(done->output_fd());
    return read_mesh(r, tetgen_s_, peak_mb_);
  }
  while (!message_waits(rank_, job_tag(id_)))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const Message m = receive_message(rank_, job_tag(id_));
  remote_ = false;
  check_status(static_cast<int>(m.word));
  Reader r(m.bytes);
  return read_mesh(r, tetgen_s_, peak_mb_);
}

void TetgenJob::check_status(int status) {
  killed_ = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  if (WIFSIGNALED(status))
    throw GeometryError("TetGen failed: its worker died of signal " +
                        std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) +
                        ")");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw GeometryError("TetGen failed: its worker exited with code " +
                        std::to_string(WEXITSTATUS(status)));
}

int tetgen_worker(int in, int out) {
  std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);  // each phase line reaches the log at once
  TetgenOutput mesh;
  double seconds = 0;
  bool ok = false;
  std::string why;
  try {
    Reader r(in);
    r.magic(input_magic);
    TetgenInput input;
    r.array(input.points);
    r.array(input.target);
    r.array(input.triangles);
    r.array(input.holes);
    std::vector<char> sw;
    r.array(sw);
    input.switches.assign(sw.begin(), sw.end());
    r.array(input.plane_segments);
    r.array(input.plane_points);
    r.array(input.plane_holes);
    const auto t0 = std::chrono::steady_clock::now();
    mesh = run_tetgen(input, true);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ok = true;
  } catch (const std::bad_alloc&) {
    why = "TetGen failed: out of memory";
  } catch (const std::exception& e) {
    why = e.what();
  }
  try {
    Writer w(out);
    w.bytes(output_magic, 8);
    w.put<std::int32_t>(ok);
    w.put(seconds);
    w.put(own_peak_mb());
    if (ok) {
      w.array(mesh.new_points);
      w.array(mesh.tets);
      w.array(mesh.neighbours);
    } else {
      w.array(std::vector<char>(why.begin(), why.end()));
    }
  } catch (const Error&) {
    return 2;
  }
  return 0;
}

}  // namespace prismesh
