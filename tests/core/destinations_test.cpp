// prismesh tests — outputs checked before a run: writable directories, no directory or device
// in the way, no two outputs one file, none a file the run reads, compared by resolved path
// and inode.
#include "core/io/destinations.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"

namespace prismesh {
namespace {

std::string error_of(const std::vector<Destination>& out, const std::vector<Source>& in = {}) {
  try {
    check_destinations(out, in);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Destinations, TheSameFileUnderTwoSpellingsIsRefused) {
  const std::string d = ::testing::TempDir() + "/dest_same";
  std::filesystem::create_directories(d + "/sub");
  EXPECT_EQ(error_of({{d + "/a.msh", "--output", "mesh"}, {d + "/b.msh", "--output", "mesh"}}), "");
  const std::string e =
      error_of({{d + "/a.msh", "--output", "mesh"}, {d + "/sub/../a.msh", "--report", "report"}});
  EXPECT_NE(e.find("--report: " + d + "/sub/../a.msh: the report is also the mesh (" + d +
                   "/a.msh, --output)"),
            std::string::npos)
      << e;
}

TEST(Destinations, AnInputIsNeverAnOutputEvenByAHardLink) {
  const std::string d = ::testing::TempDir() + "/dest_input";
  std::filesystem::create_directories(d);
  std::ofstream(d + "/in.stl") << "solid";
  std::filesystem::remove(d + "/link.json");
  ASSERT_EQ(::link((d + "/in.stl").c_str(), (d + "/link.json").c_str()), 0);
  const std::string e =
      error_of({{d + "/link.json", "--report", "report"}}, {{d + "/in.stl", "input surface"}});
  EXPECT_NE(e.find("the report would overwrite the input surface " + d + "/in.stl"),
            std::string::npos)
      << e;
}

TEST(Destinations, DirectoriesMissingDirectoriesAndDevicesAreRefused) {
  const std::string d = ::testing::TempDir() + "/dest_kinds";
  std::filesystem::create_directories(d + "/a_directory.vtu");
  EXPECT_NE(error_of({{d + "/a_directory.vtu", "--output", "mesh"}}).find("is a directory"),
            std::string::npos);
  EXPECT_NE(error_of({{d + "/missing/m.msh", "--output", "mesh"}})
                .find("cannot write into " + d + "/missing (No such file or directory)"),
            std::string::npos);
  EXPECT_NE(error_of({{"/dev/null", "--report", "report"}}).find("is not a regular file"),
            std::string::npos);
  EXPECT_NE(error_of({{d + "/" + std::string(300, 'x') + ".msh", "--output", "mesh"}})
                .find("file name longer than 255 bytes"),
            std::string::npos);
}

}  // namespace prismesh
