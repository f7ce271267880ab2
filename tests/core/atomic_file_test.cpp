// prismesh tests — files written together are renamed together: none appears unless all were
// written, a failed rename puts back every file the set replaced, a long final name still has
// room for its temporary, and a signal removes the temporaries (or waits for the renames).
#include "core/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "core/errors.h"

namespace prismesh {
namespace {

std::string fresh_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/atomic_" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

std::string text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// Runs f in a child process; its exit status.
int in_child(const std::function<void()>& f) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    f();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

}  // namespace

TEST(AtomicFile, AFailedRenamePutsBackEveryFileOfTheSet) {
  const std::string d = fresh_dir("rollback");
  std::ofstream(d + "/a.msh") << "old a";
  std::filesystem::create_directories(d + "/b.vtu/inside");  // never replaced
  {
    StagedFiles files;
    files.add(d + "/a.msh").stream() << "new a";
    files.add(d + "/c.json").stream() << "new c";
    files.add(d + "/b.vtu").stream() << "new b";
    try {
      files.commit();
      FAIL() << "a directory was replaced";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("b.vtu: write failed"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("no output was changed"), std::string::npos);
    }
  }
  EXPECT_EQ(text(d + "/a.msh"), "old a");
  EXPECT_EQ(listing(d), (std::vector<std::string>{"a.msh", "b.vtu"}));  // no c.json, no temporary
}

TEST(AtomicFile, ARenameFailingAfterOthersWerePlacedUndoesThem) {
  const std::string d = fresh_dir("undo"), gone = fresh_dir("undo_gone");
  std::ofstream(d + "/a.msh") << "old a";
  {
    StagedFiles files;
    files.add(d + "/a.msh").stream() << "new a";
    files.add(d + "/new.json").stream() << "new report";
    files.add(gone + "/b.msh").stream() << "new b";
    std::filesystem::remove_all(gone);  // its temporary with it: the last rename fails
    EXPECT_THROW(files.commit(), InputError);
  }
  EXPECT_EQ(text(d + "/a.msh"), "old a");
  EXPECT_EQ(listing(d), std::vector<std::string>{"a.msh"});
}

TEST(AtomicFile, CommitReplacesAllAndLeavesNoTemporary) {
  const std::string d = fresh_dir("commit");
  std::ofstream(d + "/a.msh") << "old a";
  StagedFiles files;
  files.add(d + "/a.msh").stream() << "new a";
  files.add(d + "/b.msh").stream() << "new b";
  EXPECT_EQ(listing(d).size(), 3u);  // a.msh and the two temporaries, hidden
  files.commit();
  EXPECT_EQ(text(d + "/a.msh"), "new a");
  EXPECT_EQ(text(d + "/b.msh"), "new b");
  EXPECT_EQ(listing(d), (std::vector<std::string>{"a.msh", "b.msh"}));
}

// One directory under two spellings is locked once: its second lock waited for the first for
// ever (found by tests/hostile/sweep.py: --report sub/../keep.msh hung).
TEST(AtomicFile, OneDirectoryUnderTwoSpellingsCommits) {
  const std::string d = fresh_dir("spellings");
  std::filesystem::create_directories(d + "/sub");
  StagedFiles files;
  files.add(d + "/a.msh").stream() << "a";
  files.add(d + "/sub/../b.json").stream() << "b";
  files.commit();
  EXPECT_EQ(listing(d), (std::vector<std::string>{"a.msh", "b.json", "sub"}));
}

TEST(AtomicFile, ANameNearNameMaxStillWrites) {
  const std::string d = fresh_dir("long");
  const std::string name = std::string(250, 'n') + ".msh";  // 254 bytes: NAME_MAX is 255
  AtomicFile f(d + "/" + name);
  f.stream() << "x";
  f.commit();
  EXPECT_EQ(listing(d), std::vector<std::string>{name});
}

TEST(AtomicFile, ASignalRemovesTheTemporaries) {
  const std::string d = fresh_dir("signal");
  const int status = in_child([&] {
    install_interrupt_cleanup();
    AtomicFile f(d + "/m.msh");
    f.stream() << "half a mesh";
    f.stream().flush();
    std::raise(SIGTERM);
  });
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_TRUE(listing(d).empty());
}

TEST(AtomicFile, ASignalWaitsForTheRenames) {
  const std::string d = fresh_dir("deferred");
  const int status = in_child([&] {
    install_interrupt_cleanup();
    DeferSignals defer;
    std::raise(SIGTERM);
    std::ofstream(d + "/after") << "still running";  // the set's renames would go here
  });
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_EQ(text(d + "/after"), "still running");
}

}  // namespace prismesh
