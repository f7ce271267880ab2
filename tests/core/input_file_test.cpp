// prismesh tests — input files and their scanners: strict numbers, refused devices, capped
// pipes, counts checked against the bytes left, lines counted.
#include "core/io/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/errors.h"

namespace prismesh {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(InputFile, IntegersAreWholeTokensInRange) {
  long long v = 0;
  EXPECT_TRUE(parse_integer("12", v) && v == 12);
  EXPECT_TRUE(parse_integer("+3", v) && v == 3);
  EXPECT_TRUE(parse_integer("-7", v) && v == -7);
  for (const char* bad :
       {"1.5", "1e3", "nan", "inf", "", "12a", " 1", "+", "++1", "9223372036854775808", "0x10"})
    EXPECT_FALSE(parse_integer(bad, v)) << bad;
}

TEST(InputFile, RealsAreWholeTokens) {
  double v = 0;
  EXPECT_TRUE(parse_real("1e5", v) && v == 1e5);
  EXPECT_TRUE(parse_real("-2.5", v) && v == -2.5);
  EXPECT_TRUE(parse_real("nan", v) && std::isnan(v));
  EXPECT_TRUE(parse_real("1e400", v) && std::isinf(v));  // named later as non-finite
  for (const char* bad : {"1,5", "1e", "0x10", "", "1.0junk", "--1"})
    EXPECT_FALSE(parse_real(bad, v)) << bad;
}

TEST(InputFile, DevicesAndDirectoriesAreRefusedAndPipesCapped) {
  EXPECT_NE(error_of([] {
              read_input_file("/dev/zero", "surface file", 1 << 20);
            }).find("/dev/zero: is a device or socket, not a surface file"),
            std::string::npos);
  const std::string dir = ::testing::TempDir() + "/input_file_dir";
  std::filesystem::create_directories(dir);
  EXPECT_NE(
      error_of([&] { read_input_file(dir, "pipeline file", 1 << 20); }).find("is a directory"),
      std::string::npos);
  const std::string pipe = ::testing::TempDir() + "/input_file_pipe";
  std::filesystem::remove(pipe);
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  std::signal(SIGPIPE, SIG_IGN);  // the reader stops at the cap: the feeder's writes then fail
  std::thread feed([&] {
    std::ofstream out(pipe, std::ios::binary);
    const std::string mib(1 << 20, 'x');
    for (int i = 0; i < 3 && out; ++i) out << mib;
  });
  const std::string e = error_of([&] { read_input_file(pipe, "surface file", 1 << 20); });
  feed.join();
  std::signal(SIGPIPE, SIG_DFL);
  EXPECT_NE(e.find("is not a regular file and gives more than 1 MiB"), std::string::npos) << e;
}

TEST(InputFile, ScannerNamesLinesAndChecksRanges) {
  TextScan s("f.txt", "3 4\n\n  x 1.5\n");
  EXPECT_EQ(s.integer("count", 0, 10), 3);
  EXPECT_EQ(error_of([&] { s.integer("count", 0, 3); }),
            "f.txt:1: count 4 is out of range (0 to 3)");
  EXPECT_EQ(error_of([&] { s.integer("index", 0, 3); }),
            "f.txt:3: index must be an integer, got 'x'");
  EXPECT_EQ(error_of([&] { s.integer("index", 0, 3); }),
            "f.txt:3: index must be an integer, got '1.5'");
  EXPECT_EQ(error_of([&] { s.real("x"); }), "f.txt:4: file ends early: expected x");
  std::string_view line;
  TextScan l("g.txt", "a\r\nb\n");
  ASSERT_TRUE(l.next_line(line));
  EXPECT_EQ(line, "a");
  EXPECT_EQ(l.line(), 1);
  ASSERT_TRUE(l.next_line(line));
  EXPECT_EQ(l.where(), "g.txt:2");
  EXPECT_FALSE(l.next_line(line));
}

TEST(InputFile, CountsMustFitTheBytesLeft) {
  EXPECT_NO_THROW(check_count_fits("f", "node", 10, 24, 240));
  EXPECT_EQ(error_of([] { check_count_fits("f", "node", 50000000, 24, 100); }),
            "f: node count 50000000 needs at least 1200000000 bytes, the file has 100 left: "
            "truncated or corrupt");
  EXPECT_EQ(error_of([] { check_count_fits("f", "node", -1, 24, 100); }),
            "f: node count -1 is negative");
}

TEST(InputFile, MessagesShowControlBytes) {
  EXPECT_EQ(escape_controls(std::string("a\x01\0b\n", 5)), "a\\x01\\x00b\\x0a");
  EXPECT_EQ(escape_controls("fl\xc3\xbcgel \xff\xc3"), "fl\xc3\xbcgel \\xff\\xc3");  // UTF-8 kept
  EXPECT_EQ(quote_token(std::string(50, 'y')), "'" + std::string(40, 'y') + "...'");
}

}  // namespace prismesh
