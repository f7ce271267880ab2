// prismesh tests — pipeline loading: unknown stages and keys, bad values, --set, prerequisites,
// and the registry's duplicate rule.
#include "core/pipeline.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace prismesh {
namespace {

std::string load_error(const std::string& yaml, std::vector<Override> ov = {}) {
  try {
    Pipeline::parse(yaml, "p.yaml", ov);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Pipeline, LoadsStagesInOrder) {
  Pipeline p =
      Pipeline::parse("stages:\n  - read_surface: {input: x.stl}\n  - classify\n", "p.yaml");
  EXPECT_EQ(p.stage_names(), (std::vector<std::string>{"read_surface", "classify"}));
}

TEST(Pipeline, UnknownStageListsValidOnes) {
  std::string e = load_error("stages:\n  - read_surface: {}\n  - smooth_everything: {}\n");
  EXPECT_NE(e.find("p.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown stage 'smooth_everything'"), std::string::npos) << e;
  EXPECT_NE(e.find("(valid: blends, classify, collisions, farfield, heights, layers"),
            std::string::npos)
      << e;
}

TEST(Pipeline, UnknownKeyNamesFileLineAndValidKeys) {
  std::string e = load_error("stages:\n  - read_surface:\n      input: a.stl\n      inptu: b\n");
  EXPECT_NE(e.find("p.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'inptu' for stage 'read_surface'"), std::string::npos) << e;
  EXPECT_NE(e.find("valid: input"), std::string::npos) << e;
}

TEST(Pipeline, IllTypedAndOutOfRangeValues) {
  const std::string head = "stages:\n  - read_surface: {input: a.stl}\n  - classify\n  - normals\n";
  std::string e = load_error(head + "  - layers:\n      h1: fast\n");
  EXPECT_NE(e.find("p.yaml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("layers.h1 must be a number, got 'fast'"), std::string::npos) << e;
  e = load_error(head + "  - layers: {N: 2.5}\n");
  EXPECT_NE(e.find("layers.N must be an integer"), std::string::npos) << e;
  e = load_error(head + "  - layers: {}\n", {{"layers", "h1", "-1e-3"}});
  EXPECT_NE(e.find("--set layers.h1"), std::string::npos) << e;
  EXPECT_NE(e.find("must be positive, got -1e-3"), std::string::npos) << e;
  e = load_error("stages:\n  - classify: {ridge_angle: 200}\n");
  EXPECT_NE(e.find("classify.ridge_angle must be between 0 and 180"), std::string::npos) << e;
}

TEST(Pipeline, OverrideOfMissingStageFails) {
  std::string e = load_error("stages:\n  - read_surface: {}\n", {{"layers", "N", "3"}});
  EXPECT_NE(e.find("no stage 'layers'"), std::string::npos) << e;
  EXPECT_THROW(parse_override("layers.N"), InputError);
  Override o = parse_override("layers.N=12");
  EXPECT_EQ(o.stage, "layers");
  EXPECT_EQ(o.key, "N");
  EXPECT_EQ(o.value, "12");
}

TEST(Pipeline, MissingPrerequisiteFailsAtLoad) {
  std::string e = load_error("stages:\n  - read_surface: {}\n  - layers: {}\n");
  EXPECT_NE(e.find("stage 'layers' needs 'normals'"), std::string::npos) << e;
}

TEST(Pipeline, BadTopLevelAndSyntax) {
  EXPECT_NE(load_error("stage:\n  - classify\n").find("unknown top-level key 'stage'"),
            std::string::npos);
  EXPECT_NE(load_error("stages: [classify\n").find("YAML syntax"), std::string::npos);
  EXPECT_NE(load_error("stages: []\n").find("non-empty list"), std::string::npos);
}

// yaml-cpp keeps a repeated key and finds only the first: refused wherever it is.
TEST(Pipeline, DuplicateKeysAndStagesAreRefused) {
  EXPECT_EQ(load_error("stages:\n  - classify: {ridge_angle: 20, ridge_angle: 40}\n"),
            "p.yaml:2: duplicate key 'ridge_angle' (first at line 2)");
  EXPECT_EQ(load_error("stages:\n  - read_surface\nstages:\n  - classify\n"),
            "p.yaml:3: duplicate key 'stages' (first at line 1)");
  EXPECT_EQ(load_error("stages:\n  - read_surface\n  - classify\n  - classify: {}\n"),
            "p.yaml:4: stage 'classify' appears twice (first at line 3)");
  EXPECT_EQ(load_error("stages:\n  - read_surface\n",
                       {{"read_surface", "input", "{a: 1, a: 2}", "--input"}}),
            "--input:1: duplicate key 'a' (first at line 1)");
}

TEST(Pipeline, BinaryAndExplodingYamlAreRefused) {
  EXPECT_EQ(load_error(std::string("stages:\n  - read_surface\0\n", 25)),
            "p.yaml:2: NUL byte: not a YAML pipeline");
  // Nine levels of ten aliases each: a billion nodes when expanded.
  std::string laughs = "a0: &a0 [x]\n";
  for (int k = 1; k <= 9; ++k) {
    laughs += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int j = 0; j < 10; ++j)
      laughs += std::string(j ? ", " : "") + "*a" + std::to_string(k - 1);
    laughs += "]\n";
  }
  EXPECT_EQ(load_error(laughs),
            "p.yaml: more than 100000 YAML nodes (aliases expanded): not a pipeline");
}

// A value from --output is named as --output, not as --set write.output.
TEST(Pipeline, CommandLineValuesAreNamedByTheirOption) {
  const std::string e =
      load_error("stages:\n  - write\n", {{"write", "output", "mesh.stl", "--output"}});
  EXPECT_EQ(e.rfind("--output: write.output has an unknown mesh format: mesh.stl", 0), 0u) << e;
}

TEST(Registry, DuplicateNameIsFatalAndNamesBothPlaces) {
  Registry<int> r("template");
  r.add({"ridge", "a", "a.cpp", 10, 1});
  EXPECT_NO_THROW(r.find("ridge"));
  r.add({"ridge", "b", "b.cpp", 20, 2});
  try {
    r.find("ridge");
    FAIL() << "duplicate not reported";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a.cpp:10 and at b.cpp:20"), std::string::npos);
  }
}

TEST(Registry, EveryStageIsRegisteredOnce) {
  auto stages = stage_registry().sorted();
  std::vector<std::string> names;
  for (auto* e : stages) names.push_back(e->name);
  for (const char* s :
       {"read_surface", "classify", "normals", "smooth_normals", "layers", "blends", "collisions",
        "outer_split", "heights", "farfield", "tetgen_fill", "write", "report"})
    EXPECT_NE(std::find(names.begin(), names.end(), s), names.end()) << s;
}

}  // namespace prismesh
