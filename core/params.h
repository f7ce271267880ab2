// prismesh — reading and validating one stage's YAML parameters. Every getter declares a key
// (with its one-line documentation); done() rejects keys nobody declared. Errors name the file
// and line (yaml-cpp Mark) or the --set option that gave the value.
#pragma once
#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace prismesh {

struct ParamDoc {
  std::string key, doc, default_value;
  std::string allowed;  // what values the key takes ("must be positive"), or "" for any
};

// A numeric range check: lo/hi bounds, open or closed.
struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0, 1e308, true, false}; }
  static Range non_negative() { return {0, 1e308, false, false}; }
  static Range at_least(double x) { return {x, 1e308, false, false}; }
  static Range between(double a, double b) { return {a, b, false, false}; }
  static Range above(double x) { return {x, 1e308, true, false}; }
  bool contains(double v) const;
  std::string values() const;  // "positive", "between 0 and 1", ...
  std::string describe() const { return "must be " + values(); }
  bool bounded() const { return lo > -1e307 || hi < 1e307; }
};

class Params {
 public:
  // `from_cli`: the keys given on the command line, each with the option that gave it
  // ("--set layers.N", "--output"), which errors name instead of a file line.
  Params(YAML::Node node, std::string stage, std::string file,
         std::map<std::string, std::string> from_cli = {});

  double number(const std::string& key, double def, const std::string& doc, Range r = {});
  // A number, or nullopt when absent or "auto" (the stage derives it from the geometry).
  std::optional<double> number_or_auto(const std::string& key, const std::string& doc,
                                       Range r = {});
  int integer(const std::string& key, int def, const std::string& doc, Range r = {});
  std::optional<int> integer_or_auto(const std::string& key, const std::string& doc, Range r = {});
  std::string text(const std::string& key, const std::string& def, const std::string& doc);
  // A string or a list of strings.
  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& def,
                                 const std::string& doc);
  bool flag(const std::string& key, bool def, const std::string& doc);
  // One of a fixed set of words.
  std::string choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& allowed, const std::string& doc);

  // A mapping of names to parameter blocks (node class -> its blend template's block), in file
  // order; a plain value v stands for {word_key: v}. Each block declares its own keys and is
  // checked by its own done(); its errors name "<stage>.<key>.<name>" and the file line.
  std::vector<std::pair<std::string, Params>> blocks(const std::string& key,
                                                     const std::string& word_key,
                                                     const std::string& doc);

  // A list of mappings (the fill's sizing regions), each a block of its own as blocks() makes
  // them, named "<stage>.<key>[i]" and anchored at its entry's line.
  std::vector<Params> sequence(const std::string& key, const std::string& doc);
  // A nested mapping as a block of its own (a region's `wake: {length: ...}`).
  Params block(const std::string& key, const std::string& doc);
  // Exactly `count` finite numbers (`[x0, y0, z0, x1, y1, z1]`), or empty when absent.
  std::vector<double> numbers(const std::string& key, size_t count, const std::string& doc);
  bool has(const std::string& key) const {
    return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
  }

  // Throws InputError for a key that no getter declared, listing the valid ones.
  void done() const;
  const std::vector<ParamDoc>& docs() const { return docs_; }
  const std::string& stage() const { return stage_; }
  // "file:line" of a key's value (or the option that gave it).
  std::string where(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  YAML::Node value(const std::string& key, const std::string& doc, const std::string& def,
                   const std::string& allowed = "");
  YAML::Node node_;
  std::string stage_, file_;
  std::map<std::string, std::string> from_cli_;
  std::vector<ParamDoc> docs_;
  std::string anchor_;          // where() of a key the block does not have ("" : the file)
  std::string kind_ = "stage";  // what done() calls the block in its error
};

}  // namespace prismesh
