// prismesh tests — TetGen in its worker process: the same mesh as the library call in this
// process, TetGen's failure as the same clean error, a worker that dies as a clean error, and a
// job dropped unfinished leaves no process behind; the job holds a core while the worker runs.
#include "plugins/tetgen_fill/tetgen_job.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <map>

#include "core/errors.h"
#include "plugins/tetgen_fill/split_fill.h"

namespace prismesh {
namespace {

// The unit box [lo, hi], each face an n x n grid of quads split into triangles, target length h
// everywhere. With boundary preservation (Y) TetGen refines only away from the faces, so the faces
// are as fine as the target; a box of 12 triangles would stay 12 tets.
TetgenInput box(double h, int n, const Vec3& lo = Vec3(0, 0, 0), const Vec3& hi = Vec3(1, 1, 1)) {
  TetgenInput in;
  std::map<std::array<int, 3>, int> id;  // grid coordinates -> point
  auto point = [&](std::array<int, 3> g) {
    auto [it, fresh] = id.emplace(g, int(in.points.size()));
    if (fresh) {
      Vec3 p;
      for (int a = 0; a < 3; ++a) p[a] = lo[a] + (hi[a] - lo[a]) * g[a] / n;
      in.points.push_back(p);
      in.target.push_back(h);
    }
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto corner = [&](int di, int dj) {
            std::array<int, 3> g;
            g[axis] = side * n, g[u] = i + di, g[v] = j + dj;
            return point(g);
          };
          const int a = corner(0, 0), b = corner(1, 0), c = corner(1, 1), d = corner(0, 1);
          if (side == 0) {  // outward normals: -axis here, +axis on the far side
            in.triangles.push_back({a, c, b});
            in.triangles.push_back({a, d, c});
          } else {
            in.triangles.push_back({a, b, c});
            in.triangles.push_back({a, c, d});
          }
        }
    }
  in.switches = "pYq1.3/15m";
  return in;
}

// Two boxes through each other: TetGen refuses them.
TetgenInput crossing_boxes() {
  TetgenInput in = box(0.3, 3);
  const TetgenInput other = box(0.3, 3, Vec3(0.5, 0.5, 0.5), Vec3(1.5, 1.5, 1.5));
  const int k = int(in.points.size());
  for (const auto& t : other.triangles) in.triangles.push_back({t[0] + k, t[1] + k, t[2] + k});
  in.points.insert(in.points.end(), other.points.begin(), other.points.end());
  in.target.insert(in.target.end(), other.target.begin(), other.target.end());
  return in;
}

bool no_children() { return ::waitpid(-1, nullptr, WNOHANG) < 0 && errno == ECHILD; }

}  // namespace

TEST(TetgenJob, SameMeshAsTheLibraryCallHere) {
  const TetgenInput in = box(0.1, 10);
  const TetgenOutput here = run_tetgen(in);
  const int threads = thread_count();
  TetgenJob job(in);
  EXPECT_EQ(thread_count(), std::max(1, threads - 1));  // the worker holds a core
  const TetgenOutput there = job.finish();
  EXPECT_EQ(thread_count(), threads);
  EXPECT_GT(there.tets.size(), 100u);
  EXPECT_EQ(there.tets, here.tets);
  EXPECT_EQ(there.new_points, here.new_points);
  EXPECT_GT(job.tetgen_seconds(), 0.0);
  EXPECT_GT(job.worker_peak_mb(), 0.0);
  EXPECT_TRUE(no_children());
}

TEST(TetgenJob, TetgensFailureIsTheSameCleanError) {
  const TetgenInput in = crossing_boxes();
  std::string here;
  try {
    run_tetgen(in);
  } catch (const GeometryError& e) {
    here = e.what();
  }
  ASSERT_NE(here.find("TetGen failed"), std::string::npos) << here;
  TetgenJob job(in);
  try {
    job.finish();
    FAIL() << "the worker filled intersecting boxes";
  } catch (const GeometryError& e) {
    EXPECT_EQ(std::string(e.what()), here);
  }
}

TEST(TetgenJob, AWorkerThatDiesIsACleanError) {
  TetgenJob job(box(0.02, 50));
  ASSERT_GT(job.worker(), 0);
  ::kill(job.worker(), SIGSEGV);
  try {
    job.finish();
    FAIL() << "a dead worker gave a mesh";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("died of signal 11"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(no_children());
}

TEST(TetgenJob, DroppedUnfinishedLeavesNoProcess) {
  pid_t pid;
  {
    TetgenJob job(box(0.02, 50));  // seconds of TetGen
    pid = job.worker();
  }
  EXPECT_TRUE(no_children());
  EXPECT_NE(::kill(pid, 0), 0);  // gone, not only reaped
}

// The split fill's fallback (split_fill.h): where one of two parts fails, the whole is filled in
// one call, the other part's worker stopped; a single part's failure is the run's.
TEST(FinishFill, AFailedPartFillsTheWholeInstead) {
  const TetgenInput whole = box(0.1, 10);
  std::vector<FillPart> parts(2);
  parts[0].in = crossing_boxes();
  parts[1].in = box(0.05, 20);
  std::vector<std::unique_ptr<TetgenJob>> jobs;
  for (const FillPart& p : parts) jobs.push_back(std::make_unique<TetgenJob>(p.in));
  const FinishedFill f = finish_fill(jobs, parts, whole);
  EXPECT_NE(f.split_failed.find("TetGen failed"), std::string::npos) << f.split_failed;
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].in.points, whole.points);
  EXPECT_EQ(parts[0].whole.size(), whole.points.size());
  ASSERT_EQ(f.outs.size(), 1u);
  EXPECT_EQ(f.outs[0].tets, run_tetgen(whole).tets);
  EXPECT_TRUE(jobs.empty());
  EXPECT_TRUE(no_children());

  std::vector<FillPart> one(1);
  one[0].in = crossing_boxes();
  jobs.clear();
  jobs.push_back(std::make_unique<TetgenJob>(one[0].in));
  EXPECT_THROW(finish_fill(jobs, one, whole), GeometryError);
}

// A half model's one call is made again with its plane facet in the other order, but not after
// its worker was killed (out of memory, most often): that is the run's error, and no worker is
// started again.
TEST(FinishFill, AKilledHalfModelCallIsNotMadeAgain) {
  TetgenInput whole = box(0.02, 50);  // seconds of TetGen
  whole.plane_segments = {{0, 1}, {1, 2}};
  whole.plane_outline = 1;
  std::vector<FillPart> one(1);
  one[0].in = box(0.02, 50);
  std::vector<std::unique_ptr<TetgenJob>> jobs;
  jobs.push_back(std::make_unique<TetgenJob>(one[0].in));
  ::kill(jobs[0]->worker(), SIGKILL);
  try {
    finish_fill(jobs, one, whole);
    FAIL() << "a killed worker gave a mesh";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("died of signal 9"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(one[0].in.plane_segments.empty());  // still the part given, not the reordered one
  jobs.clear();
  EXPECT_TRUE(no_children());
}

}  // namespace prismesh
