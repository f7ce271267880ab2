// prismesh — formatted text lines through a buffer (the SU2 and OpenFOAM writers put millions of
// short printf-formatted lines). A line of any length is written whole.
#pragma once
#include <cstdio>
#include <ostream>
#include <string>

namespace prismesh {

class TextOut {
 public:
  explicit TextOut(std::ostream& os) : os_(os) {}
  ~TextOut() { flush(); }
  TextOut(const TextOut&) = delete;
  TextOut& operator=(const TextOut&) = delete;
  template <class... A>
  void put(const char* fmt, A... a) {
    int n = std::snprintf(buf_ + n_, sizeof buf_ - n_, fmt, a...);
    if (n < 0) return;
    if (n_ + static_cast<size_t>(n) >= sizeof buf_) {  // did not fit: flush, and again
      flush();
      n = std::snprintf(buf_, sizeof buf_, fmt, a...);
      if (static_cast<size_t>(n) >= sizeof buf_) {  // longer than the buffer: on its own
        std::string line(static_cast<size_t>(n) + 1, '\0');
        std::snprintf(line.data(), line.size(), fmt, a...);
        os_.write(line.data(), n);
        return;
      }
    }
    n_ += static_cast<size_t>(n);
  }
  void flush() {
    os_.write(buf_, static_cast<std::streamsize>(n_));
    n_ = 0;
  }

 private:
  std::ostream& os_;
  char buf_[1 << 16];
  size_t n_ = 0;
};

}  // namespace prismesh
