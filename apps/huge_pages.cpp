// prismesh — the executable's allocation functions: blocks of 4 MiB and more (the layer mesh's
// arrays, the face index, TetGen's output) are asked to be backed by transparent huge pages
// (madvise; the kernel's default mode here). Each first touch of a 4 KiB page is a fault, and
// under a hypervisor a costly one: on the hemisphere-cylinder's mesh 2 the layer stages spent a
// fifth of their time in faults (bench/family.sh; layers 0.55 -> 0.35 s). Memory comes from
// malloc and goes back to free as with the default functions.
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;

void* allocate(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  if (n >= 2 * huge_page) {
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t b = (at + huge_page - 1) & ~(huge_page - 1),
                         e = (at + n) & ~(huge_page - 1);
    if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);  // a hint: may fail
  }
  return p;
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
