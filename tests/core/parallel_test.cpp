// prismesh tests — the parallel loop: every index once, the first error rethrown, and a core
// reservation taking one thread off the loops while it lasts.
#include "core/parallel.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace prismesh {
namespace {

// Sets PRISMESH_THREADS for one test, restoring it after.
class Threads {
 public:
  explicit Threads(int n) {
    if (const char* s = std::getenv("PRISMESH_THREADS")) saved_ = s, had_ = true;
    ::setenv("PRISMESH_THREADS", std::to_string(n).c_str(), 1);
  }
  ~Threads() {
    had_ ? ::setenv("PRISMESH_THREADS", saved_.c_str(), 1) : ::unsetenv("PRISMESH_THREADS");
  }

 private:
  std::string saved_;
  bool had_ = false;
};

}  // namespace

TEST(Parallel, EveryIndexOnceOnAnyThreadCount) {
  for (int t : {1, 2, 5}) {
    Threads threads(t);
    std::vector<int> hits(1000, 0);
    parallel_ranges(hits.size(), 7, [&](size_t, size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) ++hits[i];
    });
    for (int h : hits) ASSERT_EQ(h, 1) << t << " threads";
  }
}

TEST(Parallel, TheFirstErrorIsRethrownAfterAllStopped) {
  Threads threads(2);
  EXPECT_THROW(parallel_for(100,
                            [](size_t i) {
                              if (i == 40) throw std::runtime_error("forty");
                            }),
               std::runtime_error);
}

TEST(Parallel, AReservationTakesOneThreadWhileItLasts) {
  Threads threads(3);
  EXPECT_EQ(thread_count(), 3);
  {
    CoreReservation a;
    EXPECT_EQ(thread_count(), 2);
    {
      CoreReservation b, c;
      EXPECT_EQ(thread_count(), 1);  // never fewer than one
    }
    EXPECT_EQ(thread_count(), 2);
  }
  EXPECT_EQ(thread_count(), 3);
}

}  // namespace prismesh
