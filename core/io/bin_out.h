// prismesh — a buffered binary writer with optional byte swapping (UGRID's big-endian files,
// VTU's appended data).
#pragma once
#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>

namespace prismesh {

class BinOut {
 public:
  BinOut(std::ofstream& os, bool big) : os_(os), swap_(big), buf_(new unsigned char[size]) {}
  ~BinOut() { flush(); }
  template <class T>
  void put(T v) {
    if (n_ + sizeof(T) > size) flush();
    unsigned char* b = buf_.get() + n_;
    std::memcpy(b, &v, sizeof(T));
    if (swap_) std::reverse(b, b + sizeof(T));
    n_ += sizeof(T);
  }
  void flush() {
    os_.write(reinterpret_cast<const char*>(buf_.get()), static_cast<std::streamsize>(n_));
    n_ = 0;
  }

 private:
  static constexpr size_t size = 1 << 20;
  std::ofstream& os_;
  bool swap_;
  std::unique_ptr<unsigned char[]> buf_;
  size_t n_ = 0;
};

}  // namespace prismesh
