// prismesh — input files and their scanners.
#include "core/io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "core/errors.h"

namespace prismesh {
namespace {

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

}  // namespace

std::string read_input_file(const std::string& path, const std::string& what, size_t cap) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path, "cannot open " + what + " (" + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) throw InputError(path, "is a directory, not a " + what);
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) || S_ISSOCK(st.st_mode))
    throw InputError(path, "is a device or socket, not a " + what);
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (f.fd < 0) throw InputError(path, "cannot open " + what + " (" + std::strerror(errno) + ")");
  std::string data;
  const bool regular = S_ISREG(st.st_mode);
  if (regular) data.resize(static_cast<size_t>(st.st_size));
  size_t got = 0;
  for (;;) {
    if (!regular && got == data.size()) {  // grown to one byte past the cap at most
      if (data.size() > cap)
        throw InputError(path, "is not a regular file and gives more than " +
                                   std::to_string(cap >> 20) + " MiB: not a " + what);
      data.resize(std::min(cap + 1, std::max<size_t>(1 << 20, 2 * data.size())));
    }
    if (regular && got == data.size()) break;
    const ssize_t n = ::read(f.fd, data.data() + got, data.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path, "cannot read " + what + " (" + std::strerror(errno) + ")");
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  data.resize(got);
  return data;
}

namespace {

// Length of the valid UTF-8 sequence at s[i] (0: not one): names in other scripts are kept.
size_t utf8_length(std::string_view s, size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  const size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                   : c >= 0xe0 && c <= 0xef ? 3
                   : c >= 0xf0 && c <= 0xf4 ? 4
                                            : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return 0;
  return n;
}

}  // namespace

std::string escape_controls(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const unsigned char u = static_cast<unsigned char>(s[i]);
    const size_t n = u < 0x80 ? (u < 0x20 || u == 0x7f ? 0 : 1) : utf8_length(s, i);
    if (n > 0) {
      out.append(s.substr(i, n));
      i += n;
      continue;
    }
    char b[8];
    std::snprintf(b, sizeof b, "\\x%02x", u);
    out += b;
    ++i;
  }
  return out;
}

std::string quote_token(std::string_view s) {
  const bool cut = s.size() > 40;
  return "'" + escape_controls(s.substr(0, 40)) + (cut ? "...'" : "'");
}

bool parse_integer(std::string_view s, long long& v) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty() || s[0] == '+') return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

bool parse_real(std::string_view s, double& v) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty() || s[0] == '+') return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  // Out of range: strtod's overflow to infinity and underflow to zero, which later checks name
  // (a non-finite coordinate) better than "not a number" would.
  if (ec == std::errc::result_out_of_range && end == s.data() + s.size()) {
    v = std::strtod(std::string(s).c_str(), nullptr);
    return true;
  }
  return ec == std::errc() && end == s.data() + s.size();
}

TextScan::TextScan(std::string path, std::string_view text, long first_line)
    : path_(std::move(path)), text_(text), line_(first_line) {}

bool TextScan::next(std::string_view& tok) {
  if (line_end_) ++line_, line_end_ = false;
  for (;;) {
    while (pos_ < text_.size() && is_space(text_[pos_])) line_ += text_[pos_++] == '\n';
    if (pos_ >= text_.size()) return false;
    if (comments_ && text_[pos_] == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      continue;
    }
    const size_t b = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    tok = text_.substr(b, pos_ - b);
    return true;
  }
}

std::string_view TextScan::need(const std::string& what) {
  std::string_view t;
  if (!next(t)) fail("file ends early: expected " + what);
  return t;
}

long long TextScan::integer(const std::string& what, long long lo, long long hi) {
  const std::string_view t = need(what);
  long long v = 0;
  if (!parse_integer(t, v)) fail(what + " must be an integer, got " + quote_token(t));
  if (v < lo || v > hi)
    fail(what + " " + std::string(t) + " is out of range (" + std::to_string(lo) + " to " +
         std::to_string(hi) + ")");
  return v;
}

double TextScan::real(const std::string& what) {
  const std::string_view t = need(what);
  double v = 0;
  if (!parse_real(t, v)) fail(what + " must be a number, got " + quote_token(t));
  return v;
}

std::string_view TextScan::rest_of_line() {
  const size_t b = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::string_view r = text_.substr(b, pos_ - b);
  if (!r.empty() && r.back() == '\r') r.remove_suffix(1);
  return r;
}

bool TextScan::next_line(std::string_view& l) {
  if (line_end_) ++line_, line_end_ = false;
  if (pos_ >= text_.size()) return false;
  const size_t b = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  l = text_.substr(b, pos_ - b);
  if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  if (pos_ < text_.size()) ++pos_, line_end_ = true;  // counted when the next line is read
  return true;
}

std::string TextScan::where() const { return path_ + ":" + std::to_string(line_); }

void TextScan::fail(const std::string& what) const { throw InputError(where(), what); }

ByteScan::ByteScan(std::string path, std::string_view data, size_t pos, bool big)
    : path_(std::move(path)), data_(data), pos_(pos), swap_(big) {}

void ByteScan::take(void* out, size_t n, const std::string& what) {
  if (remaining() < n) fail("file ends early: expected " + what);
  unsigned char b[8];
  std::memcpy(b, data_.data() + pos_, n);
  if (swap_) std::reverse(b, b + n);
  std::memcpy(out, b, n);
  pos_ += n;
}

std::string ByteScan::where() const { return path_ + " (byte " + std::to_string(pos_) + ")"; }

void ByteScan::fail(const std::string& what) const { throw InputError(where(), what); }

void check_count_fits(const std::string& where, const std::string& what, long long count,
                      double bytes_each, size_t bytes_left) {
  if (count < 0) throw InputError(where, what + " count " + std::to_string(count) + " is negative");
  const double need = static_cast<double>(count) * bytes_each;
  if (need <= static_cast<double>(bytes_left)) return;
  char b[64];
  std::snprintf(b, sizeof b, "%.0f", need);
  throw InputError(where, what + " count " + std::to_string(count) + " needs at least " + b +
                              " bytes, the file has " + std::to_string(bytes_left) +
                              " left: truncated or corrupt");
}

}  // namespace prismesh
