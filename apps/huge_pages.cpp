// prismesh — the executable's memory on transparent huge pages. Under a hypervisor every 4 KiB
// page fault may trap, so a first touch costs far more per MiB on 4 KiB pages than on 2 MiB
// ones, freshly mapped or reused alike (bench/RESULTS.md; THP mode madvise is enough). So
// malloc's heap and blocks go on huge pages (exec_with_huge_page_malloc): a mesh's faults fall
// by an order of magnitude, TetGen's worker's most of all.
// Blocks of 32 MiB and more are also faulted in at once, on the threads the parallel loops may
// use: where the host has not backed the memory yet (a VM after a pause), a first touch of a
// huge page is slow, faster on two threads than one, and a vector's value-initialisation would
// make every first touch on one thread. Memory comes from malloc and goes back to free as with
// the default functions.
#include "apps/huge_pages.h"

#include <sys/auxv.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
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
  if (n >= fault_in_from) fault_in(p, n);
  return p;
}

void* allocate_or_null(std::size_t n) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}

}  // namespace

void exec_with_huge_page_malloc(char** argv) {
  // A set-user-id (secure) program has GLIBC_TUNABLES removed by glibc: it would exec for ever.
  if (::getauxval(AT_SECURE)) return;
  const char* now = std::getenv("GLIBC_TUNABLES");
  if (now && std::strstr(now, "glibc.malloc.hugetlb")) return;
  std::string set = now && *now ? std::string(now) + ":" : std::string();
  set += "glibc.malloc.hugetlb=1";
  // Blocks under 32 MiB from the heap, which grows in huge pages, not each mapped on its own
  // (too small for a huge page: TetGen's pools of 0.8 MB blocks made nearly all its worker's
  // faults).
  if (!now || !std::strstr(now, "glibc.malloc.mmap_threshold"))
    set += ":glibc.malloc.mmap_threshold=33554432";
  // The executable by its own path, not /proc/self/exe: the process keeps its name (ps, top).
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return;
  self[n] = '\0';
  if (::setenv("GLIBC_TUNABLES", set.c_str(), 1) != 0) return;
  ::execv(self, argv);  // returns only if it failed
}

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (std::stable_sort's buffer): left to the runtime's, their blocks would
// come from its allocator and go back to free above.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate_or_null(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate_or_null(n); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
