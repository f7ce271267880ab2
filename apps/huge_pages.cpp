// prismesh — the executable's allocation functions: blocks of 4 MiB and more (the layer mesh's
// arrays, the face index, TetGen's output) are asked to be backed by transparent huge pages
// (madvise; the kernel's default mode here). Each first touch of a 4 KiB page is a fault, and
// under a hypervisor a costly one: on the hemisphere-cylinder's mesh 2 the layer stages spent a
// fifth of their time in faults (bench/family.sh; layers 0.55 -> 0.35 s). Blocks of 32 MiB and
// more are also faulted in at once, on the threads the parallel loops may use: where the host
// has not backed the memory yet (a VM after a pause), a first touch costs about 2 ms per MiB on
// one thread and half that on two, and a vector's value-initialisation would make every first
// touch on one thread. Memory comes from malloc and goes back to free as with the default
// functions.
#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

#include "core/parallel.h"

namespace {

constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;
constexpr std::size_t fault_in_from = std::size_t{32} << 20;

// Touches every 4 KiB page of [p, p + n); huge page k on thread k mod threads.
void fault_in(void* p, std::size_t n) {
  const int threads = std::min(prismesh::thread_count(), 8);
  if (threads < 2) return;
  volatile char* c = static_cast<char*>(p);
  auto touch = [=](int t) {
    for (std::size_t b = t * huge_page; b < n; b += threads * huge_page)
      for (std::size_t at = b; at < std::min(n, b + huge_page); at += 4096) c[at] = 0;
  };
  std::vector<std::thread> pool;
  try {
    for (int t = 1; t < threads; ++t) pool.emplace_back(touch, t);
  } catch (...) {  // no thread to spare: the pages left fault in when first used
  }
  touch(0);
  for (auto& t : pool) t.join();
}

void* allocate(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  if (n >= 2 * huge_page) {
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t b = (at + huge_page - 1) & ~(huge_page - 1),
                         e = (at + n) & ~(huge_page - 1);
    if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);  // a hint: may fail
  }
  if (n >= fault_in_from) fault_in(p, n);
  return p;
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
