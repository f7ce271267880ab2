// prismesh — pipeline loading and running.
#include "core/pipeline.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

#include "core/errors.h"
#include "core/io/input_file.h"

namespace prismesh {

Override parse_override(const std::string& s) {
  auto dot = s.find('.'), eq = s.find('=');
  if (dot == std::string::npos || eq == std::string::npos || dot == 0 || eq < dot + 2)
    throw InputError("--set " + s, "expected stage.key=value");
  return {s.substr(0, dot), s.substr(dot + 1, eq - dot - 1), s.substr(eq + 1)};
}

namespace {

// A pipeline is a few hundred bytes; a pipe giving more is not one.
constexpr size_t pipeline_cap = size_t{16} << 20;
// YAML nodes visited in one pipeline, aliases expanded (a "billion laughs" file expands past it).
constexpr long node_budget = 100000;

std::string at(const std::string& file, const YAML::Node& n) {
  return file + ":" + std::to_string(n.Mark().line + 1);
}

// yaml-cpp keeps both entries of a repeated key, and a lookup finds only the first: the second
// would be silently ignored, so it is refused wherever it is.
void refuse_duplicate_keys(const YAML::Node& n, const std::string& file, long& budget) {
  if (--budget < 0)
    throw InputError(file, "more than " + std::to_string(node_budget) +
                               " YAML nodes (aliases expanded): not a pipeline");
  if (n.IsMap()) {
    std::map<std::string, int> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        throw InputError(at(file, kv.first), "a key must be a name, not a list or mapping");
      auto [it, fresh] = seen.emplace(kv.first.Scalar(), kv.first.Mark().line + 1);
      if (!fresh)
        throw InputError(at(file, kv.first), "duplicate key " + quote_token(kv.first.Scalar()) +
                                                 " (first at line " + std::to_string(it->second) +
                                                 ")");
      refuse_duplicate_keys(kv.second, file, budget);
    }
  } else if (n.IsSequence()) {
    for (const auto& e : n) refuse_duplicate_keys(e, file, budget);
  }
}

YAML::Node load_yaml(const std::string& text, const std::string& file) {
  if (const size_t nul = text.find('\0'); nul != std::string::npos)
    throw InputError(
        file + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + nul, '\n')),
        "NUL byte: not a YAML pipeline");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1), "YAML syntax: " + e.msg);
  }
  long budget = node_budget;
  refuse_duplicate_keys(root, file, budget);
  return root;
}

}  // namespace

Pipeline Pipeline::load(const std::string& path, const std::vector<Override>& overrides) {
  return parse(read_input_file(path, "pipeline file", pipeline_cap), path, overrides);
}

Pipeline Pipeline::parse(const std::string& text, const std::string& file,
                         const std::vector<Override>& overrides) {
  const YAML::Node root = load_yaml(text, file);
  if (!root.IsMap()) throw InputError(file, "a pipeline is a mapping with a 'stages' list");
  for (const auto& kv : root)
    if (kv.first.Scalar() != "stages")
      throw InputError(file + ":" + std::to_string(kv.first.Mark().line + 1),
                       "unknown top-level key '" + kv.first.Scalar() + "' (valid: stages)");
  YAML::Node stages = root["stages"];
  if (!stages || !stages.IsSequence() || stages.size() == 0)
    throw InputError(file, "'stages' must be a non-empty list");

  struct Raw {
    std::string name;
    YAML::Node params;
    int line;
    std::map<std::string, std::string> from_cli;
  };
  std::vector<Raw> raw;
  std::map<std::string, int> stage_lines;
  for (const auto& item : stages) {
    const int line = item.Mark().line + 1;
    if (item.IsScalar()) {
      raw.push_back({item.Scalar(), YAML::Node(YAML::NodeType::Map), line, {}});
    } else if (item.IsMap() && item.size() == 1) {
      auto kv = *item.begin();
      YAML::Node p = kv.second.IsNull() ? YAML::Node(YAML::NodeType::Map) : kv.second;
      raw.push_back({kv.first.Scalar(), p, line, {}});
    } else {
      throw InputError(file + ":" + std::to_string(line),
                       "each stage is a name or a one-key mapping 'name: {parameters}'");
    }
    auto [it, fresh] = stage_lines.emplace(raw.back().name, line);
    if (!fresh)
      throw InputError(file + ":" + std::to_string(line), "stage " + quote_token(raw.back().name) +
                                                              " appears twice (first at line " +
                                                              std::to_string(it->second) + ")");
  }
  for (const auto& r : raw) stage_registry().get(r.name, file + ":" + std::to_string(r.line));
  for (const Override& o : overrides) {
    bool found = false;
    for (auto& r : raw) {
      if (r.name != o.stage) continue;
      found = true;
      if (!r.params.IsMap()) r.params = YAML::Node(YAML::NodeType::Map);
      const std::string option = o.option.empty() ? "--set " + o.stage + "." + o.key : o.option;
      YAML::Node v;
      try {
        v = YAML::Load(o.value.empty() ? "''" : o.value);
      } catch (const YAML::Exception&) {
        v = YAML::Node(o.value);  // not YAML: taken as a plain string
      }
      long budget = node_budget;
      refuse_duplicate_keys(v, option, budget);
      r.params[o.key] = v.IsDefined() && !v.IsNull() ? v : YAML::Node(o.value);
      r.from_cli[o.key] = option;
    }
    if (!found) {
      std::string list;
      for (const auto& r : raw) list += (list.empty() ? "" : ", ") + r.name;
      throw InputError(
          "--set " + o.stage + "." + o.key,
          "the pipeline " + file + " has no stage '" + o.stage + "' (stages: " + list + ")");
    }
  }

  Pipeline pl;
  std::set<std::string> have;
  for (auto& r : raw) {
    const std::string where = file + ":" + std::to_string(r.line);
    const auto& entry = stage_registry().get(r.name, where);
    Params params(r.params, r.name, file, r.from_cli);
    auto stage = entry.make(params);
    params.done();
    for (const auto& need : stage->needs())
      if (!have.count(need))
        throw InputError(
            where, "stage '" + r.name + "' needs '" + need + "', which no earlier stage provides");
    for (const auto& p : stage->provides()) have.insert(p);
    pl.steps_.push_back({r.name, std::move(stage)});
  }
  std::vector<Destination> writes;
  std::vector<Source> reads = {{file, "pipeline"}};
  for (const auto& s : pl.steps_) {
    for (auto& w : s.stage->writes()) writes.push_back(std::move(w));
    for (auto& r : s.stage->reads()) reads.push_back(std::move(r));
  }
  check_destinations(writes, reads);
  return pl;
}

std::vector<std::string> Pipeline::stage_names() const {
  std::vector<std::string> v;
  for (const auto& s : steps_) v.push_back(s.name);
  return v;
}

namespace {

// A stage's errors, named by the stage.
template <class F>
void guarded(const std::string& stage, F&& f) {
  try {
    f();
  } catch (const StageError&) {
    throw;
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw StageError(stage, e.what());
  } catch (const std::bad_alloc&) {
    throw StageError(stage, "out of memory");
  }
}

// The stage's progress line for as long as it runs; the stage prints through it.
class StageProgress {
 public:
  StageProgress(Context& ctx, const std::string& stage, const ProgressSetting& s)
      : ctx_(ctx), log_(ctx.log), p_(*ctx.log, stage, s.mode, s.first, s.period) {
    ctx.log = &p_.stream(), ctx.progress = &p_;
  }
  ~StageProgress() { ctx_.log = log_, ctx_.progress = nullptr; }
  StageProgress(const StageProgress&) = delete;
  StageProgress& operator=(const StageProgress&) = delete;

 private:
  Context& ctx_;
  std::ostream* log_;
  Progress p_;
};

}  // namespace

void Pipeline::run(Context& ctx) const {
  using clock = std::chrono::steady_clock;
  ctx.report["timings_s"] = Json::object();  // re-looked up below: members may move
  ctx.report["peak_rss_mb"] = Json::object();
  ctx.started = clock::now();
  std::vector<bool> offered(steps_.size(), false);
  // A live line only on the terminal itself (tests may print the log elsewhere).
  ProgressSetting progress = progress_setting_from_environment();
  if (progress.mode == ProgressMode::live && ctx.log != &std::cerr)
    progress = {ProgressMode::lines, 10, 10};
  auto ready = [&](const Step& s) {
    for (const auto& n : s.stage->needs())
      if (!ctx.has.count(n)) return false;
    return true;
  };
  int i = 0;
  for (const auto& s : steps_) {
    ++i;
    for (size_t j = i; j < steps_.size(); ++j)
      if (!offered[j] && ready(steps_[j])) {
        offered[j] = true;
        guarded(steps_[j].name, [&] { steps_[j].stage->ahead(ctx); });
      }
    offered[i - 1] = true;
    ctx.out() << "[" << i << "/" << steps_.size() << "] " << s.name << "\n";
    const auto t0 = clock::now();
    {
      StageProgress stage_progress(ctx, s.name, progress);
      guarded(s.name, [&] { s.stage->run(ctx); });
    }
    const double dt = std::chrono::duration<double>(clock::now() - t0).count();
    ctx.report["timings_s"][s.name] = Json(dt);
    // The process's high-water mark so far: the stage where it rises holds the peak.
    rusage use{};
    getrusage(RUSAGE_SELF, &use);
    ctx.report["peak_rss_mb"][s.name] = Json(static_cast<double>(use.ru_maxrss) / 1024);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", dt);
    ctx.out() << "      " << s.name << " done in " << buf << " s\n";
    for (const auto& p : s.stage->provides()) ctx.has.insert(p);
  }
  if (!ctx.outputs.empty()) {
    const std::vector<std::string> files = ctx.outputs.paths();
    ctx.outputs.commit();
    for (const auto& f : files) ctx.out() << "      wrote " << f << "\n";
  }
}

}  // namespace prismesh
