// prismesh — a registry of named factories (stages, blend templates). Entries register from
// static objects in the plugin sources; plugins are linked as an OBJECT library straight into
// every executable, so no registration is dropped by the linker. A duplicate name is fatal: the
// first lookup throws, naming both places.
#pragma once
#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "core/errors.h"

namespace prismesh {

template <class Factory>
class Registry {
 public:
  struct Entry {
    std::string name, description, file;
    int line = 0;
    Factory make;
  };

  explicit Registry(std::string what) : what_(std::move(what)) {}

  bool add(Entry e) {
    for (const auto& x : entries_)
      if (x.name == e.name)
        duplicate_ = what_ + " '" + e.name + "' is registered twice: at " + x.file + ":" +
                     std::to_string(x.line) + " and at " + e.file + ":" + std::to_string(e.line);
    entries_.push_back(std::move(e));
    return true;
  }

  void check() const {
    if (!duplicate_.empty()) throw Error(duplicate_);
  }

  const Entry* find(const std::string& name) const {
    check();
    for (const auto& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }

  const Entry& get(const std::string& name, const std::string& where) const {
    if (const Entry* e = find(name)) return *e;
    throw InputError(where, "unknown " + what_ + " '" + name + "' (valid: " + names() + ")");
  }

  std::vector<const Entry*> sorted() const {
    check();
    std::vector<const Entry*> v;
    for (const auto& e : entries_) v.push_back(&e);
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->name < b->name; });
    return v;
  }

  std::string names() const {
    std::string s;
    for (const auto* e : sorted()) s += (s.empty() ? "" : ", ") + e->name;
    return s;
  }

 private:
  std::string what_;
  std::vector<Entry> entries_;
  std::string duplicate_;
};

}  // namespace prismesh
