// prismesh — MPI ranks as the fill's remote workers. Launched by mpirun, rank 0 runs the
// command and every other rank serves TetGen parts (plugins/tetgen_fill/part_server.h); started
// any other way, MPI is never touched and there is one rank. Rank 0 calls MPI from several
// threads, one at a time (the library is asked for MPI_THREAD_SERIALIZED; every call here holds
// one lock).
//
// Messages pass between rank 0 and one other rank: a header of two 64-bit words and then the
// bytes in chunks, all on one tag, so they arrive in order (MPI never overtakes on a tag).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace prismesh {

// Starts MPI when this process was launched by mpirun (OpenMPI's or MPICH's environment) and
// registers its end at exit; returns this process's rank (0 without mpirun).
int start_ranks(int* argc, char*** argv);
// The number of ranks (1 without mpirun, or in a build without MPI).
int rank_count();
// Whether this build has MPI (an mpirun of a build without it runs each rank alone).
bool built_with_mpi();

struct Message {
  std::uint64_t word = 0;  // the sender's: a job id, a status
  std::vector<char> bytes;
};

// Sends word and bytes to `rank` on `tag`; blocks until MPI holds them.
void send_message(int rank, int tag, std::uint64_t word, const char* bytes, size_t n);
// Whether a message from `rank` on `tag` (any tag if negative) waits; its tag in *got.
bool message_waits(int rank, int tag, int* got = nullptr);
// Receives the message from `rank` on `tag` (blocks until it is there).
Message receive_message(int rank, int tag);

// A message sent without blocking: a serving rank's reply must not wait for rank 0 to receive
// it, or a reply and a job sent at once would each wait for the other.
class Outgoing {
 public:
  Outgoing(int rank, int tag, std::uint64_t word, std::vector<char> bytes);
  ~Outgoing();  // waits until it is sent
  Outgoing(const Outgoing&) = delete;
  Outgoing& operator=(const Outgoing&) = delete;
  bool sent();  // whether MPI has delivered it (or buffered it)

 private:
  std::uint64_t header_[2];
  std::vector<char> bytes_;
  struct Requests;  // MPI's, kept out of this header
  std::unique_ptr<Requests> requests_;
};

// Rank 0 at exit sends every other rank an empty message on stop_tag; the fill cancels a job
// on cancel_tag (its id the word); a job and its reply pass on job_tag(id).
constexpr int stop_tag = 1, cancel_tag = 2;
inline int job_tag(std::uint64_t id) { return 16 + static_cast<int>(id % 30000); }

}  // namespace prismesh
