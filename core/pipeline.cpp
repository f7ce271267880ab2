// prismesh — pipeline loading and running.
#include "core/pipeline.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace prismesh {

Override parse_override(const std::string& s) {
  auto dot = s.find('.'), eq = s.find('=');
  if (dot == std::string::npos || eq == std::string::npos || dot == 0 || eq < dot + 2)
    throw InputError("--set " + s, "expected stage.key=value");
  return {s.substr(0, dot), s.substr(dot + 1, eq - dot - 1), s.substr(eq + 1)};
}

Pipeline Pipeline::load(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open pipeline file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path, overrides);
}

Pipeline Pipeline::parse(const std::string& text, const std::string& file,
                         const std::vector<Override>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1), "YAML syntax: " + e.msg);
  }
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
    std::set<std::string> from_cli;
  };
  std::vector<Raw> raw;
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
  }
  for (const auto& r : raw) stage_registry().get(r.name, file + ":" + std::to_string(r.line));
  for (const Override& o : overrides) {
    bool found = false;
    for (auto& r : raw) {
      if (r.name != o.stage) continue;
      found = true;
      if (!r.params.IsMap()) r.params = YAML::Node(YAML::NodeType::Map);
      YAML::Node v;
      try {
        v = YAML::Load(o.value.empty() ? "''" : o.value);
      } catch (const YAML::Exception&) {
        v = YAML::Node(o.value);  // not YAML: taken as a plain string
      }
      r.params[o.key] = v.IsDefined() && !v.IsNull() ? v : YAML::Node(o.value);
      r.from_cli.insert(o.key);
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

}  // namespace

void Pipeline::run(Context& ctx) const {
  using clock = std::chrono::steady_clock;
  ctx.report["timings_s"] = Json::object();  // re-looked up below: members may move
  ctx.report["peak_rss_mb"] = Json::object();
  ctx.started = clock::now();
  std::vector<bool> offered(steps_.size(), false);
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
    guarded(s.name, [&] { s.stage->run(ctx); });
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
}

}  // namespace prismesh
