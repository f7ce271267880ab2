// prismesh — minimal ordered JSON writer.
#include "core/json.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace prismesh {

Json& Json::operator[](const std::string& key) {
  if (type_ == Type::null) type_ = Type::object;
  for (auto& m : members_)
    if (m.first == key) return m.second;
  members_.emplace_back(key, Json());
  return members_.back().second;
}

const Json* Json::find(const std::string& key) const {
  for (const auto& m : members_)
    if (m.first == key) return &m.second;
  return nullptr;
}

void Json::push_back(Json v) {
  if (type_ == Type::null) type_ = Type::array;
  items_.push_back(std::move(v));
}

static void write_string(std::ostream& os, const std::string& s) {
  os << '"';
  for (char c : s) {
    if (c == '"' || c == '\\')
      os << '\\' << c;
    else if (c == '\n')
      os << "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      os << buf;
    } else
      os << c;
  }
  os << '"';
}

void Json::write(std::ostream& os, int indent) const {
  std::string pad(indent + 2, ' ');
  switch (type_) {
    case Type::null:
      os << "null";
      break;
    case Type::boolean:
      os << (b_ ? "true" : "false");
      break;
    case Type::integer:
      os << i_;
      break;
    case Type::number: {
      if (!std::isfinite(d_)) {
        os << "null";
        break;
      }
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.10g", d_);
      os << buf;
      break;
    }
    case Type::string:
      write_string(os, s_);
      break;
    case Type::array:
      os << '[';
      for (size_t i = 0; i < items_.size(); ++i) {
        if (i) os << ", ";
        items_[i].write(os, indent);
      }
      os << ']';
      break;
    case Type::object:
      if (members_.empty()) {
        os << "{}";
        break;
      }
      os << "{\n";
      for (size_t i = 0; i < members_.size(); ++i) {
        os << pad;
        write_string(os, members_[i].first);
        os << ": ";
        members_[i].second.write(os, indent + 2);
        os << (i + 1 < members_.size() ? ",\n" : "\n");
      }
      os << std::string(indent, ' ') << '}';
      break;
  }
}

std::string Json::dump() const {
  std::ostringstream s;
  write(s);
  return s.str();
}

}  // namespace prismesh
