// prismesh — stage parameter reading.
#include "core/params.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/io/input_file.h"

namespace prismesh {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::values() const {
  std::ostringstream s;
  if (lo == 0 && lo_open && hi > 1e307) return "positive";
  if (lo == 0 && !lo_open && hi > 1e307) return "zero or more";
  if (hi > 1e307) {
    s << (lo_open ? "greater than " : "at least ") << lo;
    return s.str();
  }
  s << "between " << lo << " and " << hi;
  return s.str();
}

namespace {

// What `prismesh list` says an integer key takes.
std::string integer_values(const Range& r) {
  return "must be an integer" + (r.bounded() ? ", " + r.values() : std::string());
}

}  // namespace

Params::Params(YAML::Node node, std::string stage, std::string file,
               std::map<std::string, std::string> from_cli)
    : node_(std::move(node)),
      stage_(std::move(stage)),
      file_(std::move(file)),
      from_cli_(std::move(from_cli)) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw InputError(file_ + ":" + std::to_string(node_.Mark().line + 1),
                     "stage '" + stage_ + "' takes a mapping of parameters");
}

std::string Params::where(const std::string& key) const {
  if (auto it = from_cli_.find(key); it != from_cli_.end()) return it->second;
  if (node_ && node_.IsMap() && node_[key]) {
    return file_ + ":" + std::to_string(node_[key].Mark().line + 1);
  }
  return anchor_.empty() ? file_ : anchor_;
}

void Params::fail(const std::string& key, const std::string& what) const {
  throw InputError(where(key), stage_ + "." + key + " " + what);
}

YAML::Node Params::value(const std::string& key, const std::string& doc, const std::string& def,
                         const std::string& allowed) {
  docs_.push_back({key, doc, def, allowed});
  if (!node_ || !node_.IsMap()) return YAML::Node();
  YAML::Node v = node_[key];
  if (v && !v.IsNull() && !v.IsScalar() && !v.IsSequence())
    fail(key, "must be a value, not a mapping");

  return v;
}

static double to_number(const Params& p, const std::string& key, const YAML::Node& v) {
  if (!v.IsScalar()) p.fail(key, "must be a number");
  const std::string s = v.Scalar();
  double d = 0;
  if (!parse_real(s, d)) p.fail(key, "must be a number, got " + quote_token(s));
  return d;
}

double Params::number(const std::string& key, double def, const std::string& doc, Range r) {
  std::ostringstream d;
  d << def;
  YAML::Node v = value(key, doc, d.str(), r.bounded() ? r.describe() : "");
  if (!v || v.IsNull()) return def;
  double x = to_number(*this, key, v);
  if (!r.contains(x)) fail(key, r.describe() + ", got " + v.Scalar());
  return x;
}

std::optional<double> Params::number_or_auto(const std::string& key, const std::string& doc,
                                             Range r) {
  YAML::Node v = value(key, doc, "auto", r.bounded() ? r.describe() + " or auto" : "");
  if (!v || v.IsNull() || (v.IsScalar() && v.Scalar() == "auto")) return std::nullopt;
  double x = to_number(*this, key, v);
  if (!r.contains(x)) fail(key, r.describe() + ", got " + v.Scalar());
  return x;
}

static int to_integer(const Params& p, const std::string& key, const YAML::Node& v, Range r) {
  double x = to_number(p, key, v);
  if (std::floor(x) != x || std::abs(x) > 1e9) p.fail(key, "must be an integer, got " + v.Scalar());
  if (!r.contains(x)) p.fail(key, r.describe() + ", got " + v.Scalar());
  return static_cast<int>(x);
}

int Params::integer(const std::string& key, int def, const std::string& doc, Range r) {
  YAML::Node v = value(key, doc, std::to_string(def), integer_values(r));
  if (!v || v.IsNull()) return def;
  return to_integer(*this, key, v, r);
}

std::optional<int> Params::integer_or_auto(const std::string& key, const std::string& doc,
                                           Range r) {
  YAML::Node v = value(key, doc, "auto", integer_values(r) + " or auto");
  if (!v || v.IsNull() || (v.IsScalar() && v.Scalar() == "auto")) return std::nullopt;
  return to_integer(*this, key, v, r);
}

std::string Params::text(const std::string& key, const std::string& def, const std::string& doc) {
  YAML::Node v = value(key, doc, def);
  if (!v || v.IsNull()) return def;
  if (!v.IsScalar()) fail(key, "must be a string");
  return v.Scalar();
}

std::vector<std::string> Params::texts(const std::string& key, const std::vector<std::string>& def,
                                       const std::string& doc) {
  std::string d;
  for (const auto& s : def) d += (d.empty() ? "" : ", ") + s;
  YAML::Node v = value(key, doc, d);
  if (!v || v.IsNull()) return def;
  if (v.IsScalar()) return {v.Scalar()};
  std::vector<std::string> out;
  for (const auto& e : v) {
    if (!e.IsScalar()) fail(key, "must be a string or a list of strings");
    out.push_back(e.Scalar());
  }
  if (out.empty()) fail(key, "must not be an empty list");
  return out;
}

bool Params::flag(const std::string& key, bool def, const std::string& doc) {
  YAML::Node v = value(key, doc, def ? "true" : "false", "true or false");
  if (!v || v.IsNull()) return def;
  const std::string s = v.IsScalar() ? v.Scalar() : "";
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail(key, "must be true or false, got '" + s + "'");
}

std::string Params::choice(const std::string& key, const std::string& def,
                           const std::vector<std::string>& allowed, const std::string& doc) {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  std::string s = text(key, def, doc);
  docs_.back().allowed = "one of " + list;
  for (const auto& a : allowed)
    if (a == s) return s;
  fail(key, "must be one of " + list + ", got '" + s + "'");
}

std::vector<std::pair<std::string, Params>> Params::blocks(const std::string& key,
                                                           const std::string& word_key,
                                                           const std::string& doc) {
  docs_.push_back({key, doc, "{}", ""});
  std::vector<std::pair<std::string, Params>> out;
  if (!node_ || !node_.IsMap() || !node_[key] || node_[key].IsNull()) return out;
  YAML::Node v = node_[key];
  if (!v.IsMap()) fail(key, "must be a mapping of names");
  const auto cli = from_cli_.find(key);
  for (const auto& kv : v) {
    const std::string name = kv.first.Scalar();
    YAML::Node block = kv.second;
    if (block.IsScalar()) {
      block.reset(YAML::Node(YAML::NodeType::Map));
      block[word_key] = kv.second;
    } else if (!block.IsMap()) {
      fail(key, "values must be names or mappings");
    }
    std::map<std::string, std::string> block_cli;
    if (cli != from_cli_.end())
      for (const auto& b : block) block_cli[b.first.Scalar()] = cli->second;
    Params p(block, stage_ + "." + key + "." + name, file_, block_cli);
    p.anchor_ = cli != from_cli_.end() ? cli->second
                                       : file_ + ":" + std::to_string(kv.first.Mark().line + 1);
    p.kind_ = "block";
    out.emplace_back(name, std::move(p));
  }
  return out;
}

std::vector<Params> Params::sequence(const std::string& key, const std::string& doc) {
  docs_.push_back({key, doc, "[]", ""});
  std::vector<Params> out;
  if (!has(key)) return out;
  const YAML::Node v = node_[key];
  if (!v.IsSequence()) fail(key, "must be a list of mappings");
  const auto cli = from_cli_.find(key);
  for (size_t i = 0; i < v.size(); ++i) {
    const YAML::Node entry = v[i];
    if (!entry.IsMap()) fail(key, "entries must be mappings");
    std::map<std::string, std::string> entry_cli;
    if (cli != from_cli_.end())
      for (const auto& kv : entry) entry_cli[kv.first.Scalar()] = cli->second;
    Params p(entry, stage_ + "." + key + "[" + std::to_string(i) + "]", file_, entry_cli);
    p.anchor_ =
        cli != from_cli_.end() ? cli->second : file_ + ":" + std::to_string(entry.Mark().line + 1);
    p.kind_ = "entry";
    out.push_back(std::move(p));
  }
  return out;
}

Params Params::block(const std::string& key, const std::string& doc) {
  docs_.push_back({key, doc, "{}", ""});
  YAML::Node v = has(key) ? node_[key] : YAML::Node(YAML::NodeType::Map);
  if (!v.IsMap()) fail(key, "must be a mapping");
  std::map<std::string, std::string> block_cli;
  if (const auto cli = from_cli_.find(key); cli != from_cli_.end())
    for (const auto& kv : v) block_cli[kv.first.Scalar()] = cli->second;
  Params p(v, stage_ + "." + key, file_, block_cli);
  p.anchor_ = where(key);
  p.kind_ = "block";
  return p;
}

std::vector<double> Params::numbers(const std::string& key, size_t count, const std::string& doc) {
  const std::string allowed = std::to_string(count) + " numbers";
  const YAML::Node v = value(key, doc, "none", allowed);
  if (!v || v.IsNull()) return {};
  if (!v.IsSequence() || v.size() != count) fail(key, "must be a list of " + allowed);
  std::vector<double> out;
  for (const auto& e : v) out.push_back(to_number(*this, key, e));
  for (double x : out)
    if (!std::isfinite(x)) fail(key, "must be finite numbers");
  return out;
}

void Params::done() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    bool known = false;
    for (const auto& d : docs_) known |= d.key == k;
    if (known) continue;
    std::string list;
    for (const auto& d : docs_) list += (list.empty() ? "" : ", ") + d.key;
    auto cli = from_cli_.find(k);
    std::string where = cli != from_cli_.end()
                            ? cli->second
                            : file_ + ":" + std::to_string(kv.first.Mark().line + 1);
    throw InputError(where, "unknown key '" + k + "' for " + kind_ + " '" + stage_ +
                                "' (valid: " + (list.empty() ? "none" : list) + ")");
  }
}

}  // namespace prismesh
