// prismesh — MPI ranks (ranks.h). Without PRISMESH_MPI (no MPI found at configure time) there
// is one rank and the messages are never sent.
#include "core/ranks.h"

#include <cstdlib>
#include <mutex>

#include "core/errors.h"

#ifdef PRISMESH_MPI
#include <mpi.h>
#endif

namespace prismesh {
namespace {

bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

}  // namespace

#ifdef PRISMESH_MPI
namespace {

std::mutex mpi_lock;
int ranks = 1, own_rank = 0;
constexpr size_t chunk = size_t{1} << 30;  // MPI counts are ints

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw Error(std::string("MPI: ") + what + " failed");
}

void stop_at_exit() {
  std::lock_guard<std::mutex> l(mpi_lock);
  if (own_rank == 0) {
    const std::uint64_t header[2] = {0, 0};
    for (int r = 1; r < ranks; ++r) MPI_Send(header, 2, MPI_UINT64_T, r, stop_tag, MPI_COMM_WORLD);
  }
  MPI_Finalize();
}

}  // namespace

int start_ranks(int* argc, char*** argv) {
  if (!launched_by_mpirun()) return 0;
  int provided = 0;
  if (MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS ||
      provided < MPI_THREAD_SERIALIZED)
    throw Error("MPI: cannot start with calls from several threads (MPI_THREAD_SERIALIZED)");
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  MPI_Comm_rank(MPI_COMM_WORLD, &own_rank);
  std::atexit(stop_at_exit);
  return own_rank;
}

int rank_count() { return ranks; }
bool built_with_mpi() { return true; }

void send_message(int rank, int tag, std::uint64_t word, const char* bytes, size_t n) {
  std::lock_guard<std::mutex> l(mpi_lock);
  const std::uint64_t header[2] = {word, n};
  check(MPI_Send(header, 2, MPI_UINT64_T, rank, tag, MPI_COMM_WORLD), "send");
  for (size_t at = 0; at < n; at += chunk)
    check(MPI_Send(bytes + at, static_cast<int>(std::min(chunk, n - at)), MPI_BYTE, rank, tag,
                   MPI_COMM_WORLD),
          "send");
}

bool message_waits(int rank, int tag, int* got) {
  std::lock_guard<std::mutex> l(mpi_lock);
  int flag = 0;
  MPI_Status st;
  check(MPI_Iprobe(rank, tag < 0 ? MPI_ANY_TAG : tag, MPI_COMM_WORLD, &flag, &st), "probe");
  if (flag && got) *got = st.MPI_TAG;
  return flag != 0;
}

Message receive_message(int rank, int tag) {
  std::lock_guard<std::mutex> l(mpi_lock);
  std::uint64_t header[2];
  check(MPI_Recv(header, 2, MPI_UINT64_T, rank, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receive");
  Message m;
  m.word = header[0];
  m.bytes.resize(header[1]);
  for (size_t at = 0; at < m.bytes.size(); at += chunk)
    check(MPI_Recv(m.bytes.data() + at, static_cast<int>(std::min(chunk, m.bytes.size() - at)),
                   MPI_BYTE, rank, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "receive");
  return m;
}

struct Outgoing::Requests {
  std::vector<MPI_Request> r;
};

Outgoing::Outgoing(int rank, int tag, std::uint64_t word, std::vector<char> bytes)
    : header_{word, bytes.size()}, bytes_(std::move(bytes)), requests_(new Requests) {
  std::lock_guard<std::mutex> l(mpi_lock);
  auto& R = requests_->r;
  R.emplace_back();
  check(MPI_Isend(header_, 2, MPI_UINT64_T, rank, tag, MPI_COMM_WORLD, &R.back()), "send");
  for (size_t at = 0; at < bytes_.size(); at += chunk) {
    R.emplace_back();
    check(MPI_Isend(bytes_.data() + at, static_cast<int>(std::min(chunk, bytes_.size() - at)),
                    MPI_BYTE, rank, tag, MPI_COMM_WORLD, &R.back()),
          "send");
  }
}

Outgoing::~Outgoing() {
  std::lock_guard<std::mutex> l(mpi_lock);
  MPI_Waitall(static_cast<int>(requests_->r.size()), requests_->r.data(), MPI_STATUSES_IGNORE);
}

bool Outgoing::sent() {
  std::lock_guard<std::mutex> l(mpi_lock);
  int flag = 0;
  check(MPI_Testall(static_cast<int>(requests_->r.size()), requests_->r.data(), &flag,
                    MPI_STATUSES_IGNORE),
        "send");
  return flag != 0;
}

#else

// Each rank would run the whole command and write the same files.
int start_ranks(int*, char***) {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!size) size = std::getenv("PMI_SIZE");
  if (launched_by_mpirun() && size && std::atoi(size) > 1)
    throw Error(
        "this prismesh was built without MPI, so it cannot run on several ranks "
        "(install libopenmpi-dev and build again)");
  return 0;
}
int rank_count() { return 1; }
bool built_with_mpi() { return false; }

namespace {
[[noreturn]] void no_mpi() { throw Error("this prismesh was built without MPI"); }
}  // namespace

struct Outgoing::Requests {};
void send_message(int, int, std::uint64_t, const char*, size_t) { no_mpi(); }
bool message_waits(int, int, int*) { no_mpi(); }
Message receive_message(int, int) { no_mpi(); }
Outgoing::Outgoing(int, int, std::uint64_t, std::vector<char>) { no_mpi(); }
Outgoing::~Outgoing() = default;
bool Outgoing::sent() { return true; }

#endif

}  // namespace prismesh
