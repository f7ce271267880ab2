// prismesh — YAML pipeline files: an ordered list of stages, each with its parameters:
//   stages:
//     - read_surface: {input: share/geometry/default.stl}
//     - classify: {ridge_angle: 30}
// Unknown stages and keys, duplicate keys and stages, ill-typed values, missing prerequisites and
// output files that cannot be written (destinations.h) fail at load time.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/stage.h"

namespace prismesh {

struct Override {
  std::string stage, key, value;  // from --set stage.key=value (or --input/--output/--report)
  std::string option = "";        // the option, for messages; empty: "--set stage.key"
};

class Pipeline {
 public:
  static Pipeline load(const std::string& path, const std::vector<Override>& overrides = {});
  static Pipeline parse(const std::string& yaml_text, const std::string& name,
                        const std::vector<Override>& overrides = {});
  // Runs every stage in order, printing progress and timings; records them in ctx.report. The
  // files the stages wrote are renamed into place together at the end.
  void run(Context& ctx) const;
  std::vector<std::string> stage_names() const;

 private:
  struct Step {
    std::string name;
    std::unique_ptr<Stage> stage;
  };
  std::vector<Step> steps_;
};

// Parses "stage.key=value"; throws InputError naming the option.
Override parse_override(const std::string& s);

}  // namespace prismesh
