// prismesh — a minimal ordered JSON value for the report (insertion order kept, so output is
// deterministic and reads in pipeline order).
#pragma once
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace prismesh {

class Json {
 public:
  enum class Type { null, boolean, number, integer, string, array, object };
  Json() = default;
  Json(bool b) : type_(Type::boolean), b_(b) {}
  Json(double d) : type_(Type::number), d_(d) {}
  Json(int i) : type_(Type::integer), i_(i) {}
  Json(long i) : type_(Type::integer), i_(i) {}
  Json(long long i) : type_(Type::integer), i_(i) {}
  Json(unsigned long i) : type_(Type::integer), i_(static_cast<long long>(i)) {}
  Json(const char* s) : type_(Type::string), s_(s) {}
  Json(std::string s) : type_(Type::string), s_(std::move(s)) {}
  static Json array() {
    Json j;
    j.type_ = Type::array;
    return j;
  }
  static Json object() {
    Json j;
    j.type_ = Type::object;
    return j;
  }

  // Object access: inserts a null member when missing (keeps first-insertion order).
  Json& operator[](const std::string& key);
  const Json* find(const std::string& key) const;
  void push_back(Json v);
  Type type() const { return type_; }
  double number() const { return type_ == Type::integer ? static_cast<double>(i_) : d_; }
  const std::string& str() const { return s_; }
  size_t size() const { return type_ == Type::object ? members_.size() : items_.size(); }
  const std::vector<std::pair<std::string, Json>>& members() const { return members_; }
  const std::vector<Json>& items() const { return items_; }

  void write(std::ostream& os, int indent = 0) const;
  std::string dump() const;

 private:
  Type type_ = Type::null;
  bool b_ = false;
  double d_ = 0;
  long long i_ = 0;
  std::string s_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

}  // namespace prismesh
