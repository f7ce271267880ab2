// prismesh — errors: one hierarchy, every message a single line naming the problem and place.
#pragma once
#include <stdexcept>
#include <string>

namespace prismesh {

// Base of everything prismesh throws on purpose; main prints what() and exits non-zero.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input file, YAML key or command-line value: `where` is "file:line" or "--set key".
class InputError : public Error {
 public:
  InputError(const std::string& where, const std::string& what) : Error(where + ": " + what) {}
};

// The geometry cannot be meshed as asked (names the elements or nodes involved).
class GeometryError : public Error {
 public:
  using Error::Error;
};

// A stage failed: message prefixed by the stage name.
class StageError : public Error {
 public:
  StageError(const std::string& stage, const std::string& what) : Error(stage + ": " + what) {}
};

}  // namespace prismesh
