// prismesh — reading an input file whole, and the strict scanners every reader parses it with.
// Every count, index, id and tag in a file is an integer token range-checked before use (a NaN
// or fractional "index" compared as a double passes `v < 0 || v >= n`); every declared count is
// checked against the bytes left before anything is allocated for it; every error names the
// file and its line (text) or byte offset (binary).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace prismesh {

// The bytes of `path`: a regular file in one read; a pipe or FIFO read up to `cap` bytes; a
// directory, a device (/dev/zero reads for ever) or a socket refused. `what` names the file's
// role in messages ("surface file").
std::string read_input_file(const std::string& path, const std::string& what, size_t cap);

// A token fit to quote in a one-line message: escaped as below, at most 40 bytes.
std::string quote_token(std::string_view s);
// Every control byte, and every byte that is not part of valid UTF-8, of a message escaped as
// \xNN (main prints errors on one line, and garbage must not reach the user's terminal raw).
std::string escape_controls(std::string_view s);

// Strict number tokens: the whole token, nothing before or after.
bool parse_integer(std::string_view s, long long& v);  // optional sign, digits, no overflow
bool parse_real(std::string_view s, double& v);        // as strtod, "nan" and "inf" included

// Whitespace-separated tokens of a text, with the line of each.
class TextScan {
 public:
  TextScan(std::string path, std::string_view text, long first_line = 1);
  // The next token (false at the end); `#` starts a comment to the end of the line when
  // comments are on.
  bool next(std::string_view& tok);
  // The next token, or "PATH:LINE: file ends early: expected WHAT".
  std::string_view need(const std::string& what);
  // An integer token in [lo, hi], else an error naming `what` and the token.
  long long integer(const std::string& what, long long lo, long long hi);
  double real(const std::string& what);
  // The rest of the current line (after the last token read), without its end.
  std::string_view rest_of_line();
  // The next line whole (false at the end); line() is its number until the next read.
  bool next_line(std::string_view& line);
  void comments(bool on) { comments_ = on; }
  long line() const { return line_; }
  size_t remaining() const { return text_.size() - pos_; }
  std::string where() const;  // "PATH:LINE"
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string path_;
  std::string_view text_;
  size_t pos_ = 0;
  long line_ = 1;
  bool line_end_ = false;  // next_line took a line's end: the line count follows at the next read
  bool comments_ = false;
};

// Little- or big-endian binary values of a file, bounds-checked.
class ByteScan {
 public:
  ByteScan(std::string path, std::string_view data, size_t pos, bool big);
  template <class T>
  T get(const std::string& what) {
    T v;
    take(&v, sizeof(T), what);
    return v;
  }
  size_t pos() const { return pos_; }
  size_t remaining() const { return data_.size() - pos_; }
  std::string where() const;  // "PATH (byte N)"
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void take(void* out, size_t n, const std::string& what);
  std::string path_;
  std::string_view data_;
  size_t pos_;
  bool swap_;
};

// Refuses a declared count whose items cannot fit in the bytes left: `bytes_each` is the
// fewest bytes one item can take (binary: exact; text: one per number).
void check_count_fits(const std::string& where, const std::string& what, long long count,
                      double bytes_each, size_t bytes_left);

}  // namespace prismesh
