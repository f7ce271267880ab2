// prismesh tests — progress lines (core/progress.h): plain lines in a log, a live line on a
// terminal that never breaks into the stage's own lines, nothing for a short stage, and the
// environment's setting.
#include "core/progress.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <thread>

#include "core/errors.h"

namespace prismesh {
namespace {

void wait(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(Progress, LinesModePrintsPlainLinesWithPhaseFractionAndTime) {
  std::ostringstream log;
  {
    Progress p(log, "tetgen_fill", ProgressMode::lines, 0.05, 0.05);
    p.phase("refining", 0.5);
    wait(0.3);
  }
  const std::string s = log.str();
  EXPECT_GE(count(s, "      ... tetgen_fill: refining, 50% ("), 1u) << s;
  EXPECT_EQ(s.find('\r'), std::string::npos);
  EXPECT_EQ(count(s, "\n"), count(s, "      ... "));  // whole lines
  EXPECT_NE(s.find(" s)\n"), std::string::npos) << s;
}

TEST(Progress, ShortStagePrintsNothing) {
  std::ostringstream log;
  {
    Progress p(log, "classify", ProgressMode::lines, 10, 10);
    p.stream() << "      12 ridges\n";
  }
  EXPECT_EQ(log.str(), "      12 ridges\n");
  std::ostringstream off;
  {
    Progress p(off, "classify", ProgressMode::off, 0, 0.01);
    wait(0.05);
  }
  EXPECT_EQ(off.str(), "");
  std::ostream discard(nullptr);  // a log with no buffer, as the in-process test runs use
  {
    Progress p(discard, "layers", ProgressMode::live, 0, 0.01);
    p.stream() << "      gone\n";
    wait(0.05);
  }
}

// The live line is erased before the stage prints, never drawn into a line the stage has begun,
// and erased at the end.
TEST(Progress, LiveLineStaysOutOfTheStagesLines) {
  std::ostringstream log;
  {
    Progress p(log, "collisions", ProgressMode::live, 0.02, 0.02);
    p.phase("round 1");
    wait(0.15);
    p.stream() << "      partial";
    wait(0.15);
    p.stream() << " line\n";
    wait(0.15);
  }
  const std::string s = log.str();
  EXPECT_NE(s.find("\r      ... collisions: round 1 ("), std::string::npos) << s;
  EXPECT_NE(s.find("\r\033[K      partial line\n"), std::string::npos) << s;
  const std::string after = s.substr(s.rfind('\n') + 1);  // a live line drawn since: erased
  EXPECT_TRUE(after.empty() || after.substr(after.size() - 4) == "\r\033[K") << s;
}

TEST(Progress, WatchedPhaseIsAskedAtEachTick) {
  std::ostringstream log;
  int asked = 0;
  {
    Progress p(log, "tetgen_fill", ProgressMode::lines, 0.02, 0.02);
    p.watch([&] { return "TetGen: refining mesh; worker " + std::to_string(++asked) + " MB"; });
    wait(0.2);
    p.watch(nullptr);
    p.phase("taking TetGen's tets");
    wait(0.1);
  }
  EXPECT_GE(asked, 1);
  EXPECT_NE(log.str().find("TetGen: refining mesh; worker 1 MB"), std::string::npos);
  EXPECT_NE(log.str().find("taking TetGen's tets ("), std::string::npos);
}

TEST(Progress, SettingFromTheEnvironment) {
  auto with = [](const char* v) {
    ::setenv("PRISMESH_PROGRESS", v, 1);
    const ProgressSetting s = progress_setting_from_environment();
    ::unsetenv("PRISMESH_PROGRESS");
    return s;
  };
  EXPECT_EQ(with("off").mode, ProgressMode::off);
  EXPECT_EQ(with("live").mode, ProgressMode::live);
  EXPECT_EQ(with("lines").period, 10);
  const ProgressSetting s = with("lines:0.5");
  EXPECT_EQ(s.mode, ProgressMode::lines);
  EXPECT_EQ(s.period, 0.5);
  EXPECT_EQ(s.first, 0.5);
  for (const char* bad : {"loud", "lines:", "lines:0", "lines:x", "lines:1e9"}) {
    try {
      with(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("PRISMESH_PROGRESS"), std::string::npos);
      ::unsetenv("PRISMESH_PROGRESS");
    }
  }
}

}  // namespace prismesh
