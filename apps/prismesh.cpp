// prismesh — command line: run a pipeline, check a mesh, list stages, generate test shapes.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "apps/huge_pages.h"
#include "core/blend_template.h"
#include "core/errors.h"
#include "core/io/input_file.h"
#include "core/io/interrupt.h"
#include "core/io/mesh_file.h"
#include "core/io/slice_svg.h"
#include "core/io/surface_file.h"
#include "core/mesh_check.h"
#include "core/mesh_quality.h"
#include "core/pipeline.h"
#include "core/progress.h"
#include "core/ranks.h"
#include "core/shapes/shapes.h"
#include "plugins/tetgen_fill/part_server.h"

namespace prismesh {
namespace {

const char* kUsage =
    "usage:\n"
    "  prismesh run PIPELINE.yaml [--input SURFACE] [--output MESH] [--report REPORT.json]\n"
    "                             [--set stage.key=value ...]\n"
    "      run the stages of PIPELINE; exit 0 only when a valid mesh was written\n"
    "  prismesh check MESH [--surface SURFACE]\n"
    "      validate MESH (.ugrid, .lb8.ugrid, .b8.ugrid, .msh); exit 0 iff valid\n"
    "  prismesh list [--params | --markdown]\n"
    "      the registered stages and blend templates, each with its parameters (key, default,\n"
    "      meaning, allowed values); --markdown: as README.md's reference tables\n"
    "  prismesh slice MESH --plane x|y|z=VALUE [--window U0,U1,V0,V1] --output CUT.svg\n"
    "      picture of the cells cut by a plane (layers and blends), coloured by cell type\n"
    "  prismesh shape NAME [key=value ...] --output SURFACE.stl\n"
    "      write a smooth test body (sphere, ellipsoid, torus, capsule, cylinder, ...)\n"
    "  prismesh --help | --version\n";

std::string need_value(int& i, int argc, char** argv) {
  if (i + 1 >= argc) throw InputError(argv[i], "needs a value");
  return argv[++i];
}

int cmd_run(int argc, char** argv) {
  std::string pipeline;
  std::vector<Override> ov;
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--input")
      ov.push_back({"read_surface", "input", need_value(i, argc, argv), a});
    else if (a == "--output")
      ov.push_back({"write", "output", need_value(i, argc, argv), a});
    else if (a == "--report")
      ov.push_back({"report", "json", need_value(i, argc, argv), a});
    else if (a == "--set")
      ov.push_back(parse_override(need_value(i, argc, argv)));
    else if (a.rfind("--", 0) == 0)
      throw InputError(a, "unknown option for run");
    else if (pipeline.empty())
      pipeline = a;
    else
      throw InputError(a, "unexpected argument (one pipeline file)");
  }
  if (pipeline.empty()) throw InputError("run", "needs a PIPELINE.yaml");
  Pipeline p = Pipeline::load(pipeline, ov);
  Context ctx;
  p.run(ctx);
  return 0;
}

int cmd_check(int argc, char** argv) {
  std::string mesh, surface;
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--surface")
      surface = need_value(i, argc, argv);
    else if (a.rfind("--", 0) == 0)
      throw InputError(a, "unknown option for check");
    else if (mesh.empty())
      mesh = a;
    else
      throw InputError(a, "unexpected argument (one mesh file)");
  }
  if (mesh.empty()) throw InputError("check", "needs a MESH file");
  const ProgressSetting ps = progress_setting_from_environment();
  // On stderr while the check runs, gone before its result is printed on stdout.
  std::optional<Progress> progress(std::in_place, std::cerr, "check", ps.mode, ps.first, ps.period);
  progress->phase("reading " + mesh);
  VolumeMesh m = read_mesh(mesh);
  std::vector<std::array<Vec3, 3>> wall;
  CheckOptions opt;
  if (!surface.empty()) {
    RawSurface s = read_surface_file(surface);
    for (const auto& t : s.tris) wall.push_back({s.points[t[0]], s.points[t[1]], s.points[t[2]]});
    opt.surface = &wall;
    bool tagged = false;
    for (const auto& t : m.tags) tagged |= t.kind != BoundaryKind::wall;
    if (!tagged)
      throw InputError(mesh,
                       "no boundary tag is marked farfield (missing .mapbc or names), so "
                       "the wall cannot be told apart");
  }
  progress->phase("validating");
  CheckResult r = check_mesh(m, opt);
  progress->phase("cell quality (OpenFOAM's measures)");
  const std::string quality = r.ok ? quality_line(mesh_quality(m)) : "";
  progress.reset();
  std::printf("%s: %zu points, %zu cells (tet %zu, pyramid %zu, prism %zu, hex %zu)\n",
              mesh.c_str(), m.points.size(), m.cell_count(), m.tets.size(), m.pyramids.size(),
              m.prisms.size(), m.hexes.size());
  std::printf("  boundary faces %zu, interior faces %zu, min scaled Jacobian %.6g\n",
              r.exposed_faces, r.interior_faces, r.min_scaled_jacobian);
  std::printf("  cell volume %.12g, boundary volume %.12g\n", r.cell_volume, r.boundary_volume);
  for (const auto& f : r.failures) std::printf("  FAIL %s\n", f.c_str());
  if (r.ok) std::printf("  %s\n", quality.c_str());
  std::printf("%s\n", r.ok ? "valid" : "INVALID");
  return r.ok ? 0 : 1;
}

// The keys a stage's constructor (or a template's factory) declares, read from an empty block
// (so every key at its default): the list can never drift from the code.
template <class Make>
std::vector<ParamDoc> declared(const std::string& name, const Make& make) {
  Params p(YAML::Node(), name, "prismesh list");
  try {
    make(p);
  } catch (const Error&) {  // one that needs a key given: what it declared so far
  }
  return p.docs();
}

std::string one_param(const ParamDoc& d) {
  return d.key + " = " + d.default_value + ": " + d.doc +
         (d.allowed.empty() ? "" : "; " + d.allowed);
}

void print_plain() {
  std::printf("stages (parameters as key = default: meaning):\n");
  for (const auto* e : stage_registry().sorted()) {
    std::printf("  %-14s %s  [%s:%d]\n", e->name.c_str(), e->description.c_str(), e->file.c_str(),
                e->line);
    for (const ParamDoc& d : declared(e->name, e->make))
      std::printf("      %s\n", one_param(d).c_str());
  }
  std::printf(
      "blend templates (node class/name, * = default; choose with normals.templates, e.g.\n"
      "{convex_convex_ridge: single_hex} or {convex_convex_ridge: {template: fan, width: "
      "0.5}}):\n");
  for (const auto* e : template_registry().sorted()) {
    const bool is_default = default_template(e->make.cls) == e->name;
    std::printf("  %-36s %s %s  [%s:%d]\n", e->name.c_str(), is_default ? "*" : " ",
                e->description.c_str(), e->file.c_str(), e->line);
    for (const ParamDoc& d : declared(e->name, e->make.make))
      std::printf("      %s\n", one_param(d).c_str());
  }
  std::string missing;
  for (int c = 0; c < node_class_count; ++c)
    if (default_template(static_cast<NodeClass>(c)).empty())
      missing += std::string(missing.empty() ? "" : ", ") + name(static_cast<NodeClass>(c));
  if (!missing.empty()) std::printf("node classes without a template yet: %s\n", missing.c_str());
}

// The same as two Markdown tables: README.md's reference between its "parameters" markers, which
// a test keeps equal to this output.
std::string cell(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}
void print_markdown() {
  std::printf("| stage | what it does | keys: default, meaning |\n|---|---|---|\n");
  for (const auto* e : stage_registry().sorted()) {
    std::string keys;
    for (const ParamDoc& d : declared(e->name, e->make))
      keys +=
          (keys.empty() ? "" : "<br>") + cell("`" + d.key + "` = " + d.default_value + ": " +
                                              d.doc + (d.allowed.empty() ? "" : "; " + d.allowed));
    std::printf("| `%s` | %s | %s |\n", e->name.c_str(), cell(e->description).c_str(),
                keys.empty() ? "-" : keys.c_str());
  }
  std::printf("\n| node class/template | default | what it builds | keys |\n|---|---|---|---|\n");
  for (const auto* e : template_registry().sorted()) {
    std::string keys;
    for (const ParamDoc& d : declared(e->name, e->make.make))
      keys +=
          (keys.empty() ? "" : "<br>") + cell("`" + d.key + "` = " + d.default_value + ": " +
                                              d.doc + (d.allowed.empty() ? "" : "; " + d.allowed));
    std::printf("| `%s` | %s | %s | %s |\n", e->name.c_str(),
                default_template(e->make.cls) == e->name ? "yes" : "", cell(e->description).c_str(),
                keys.empty() ? "-" : keys.c_str());
  }
}

int cmd_list(int argc, char** argv) {
  const std::string how = argc > 2 ? argv[2] : "";
  if (argc > 3 || (!how.empty() && how != "--params" && how != "--markdown"))
    throw InputError(argc > 3 ? argv[3] : argv[2],
                     "unknown option for list (valid: --params, --markdown)");
  if (how == "--markdown")
    print_markdown();
  else
    print_plain();
  return 0;
}

// "U0,U1,V0,V1": four finite numbers, nothing else, an ascending range each.
bool parse_window(const std::string& s, double w[4]) {
  size_t from = 0;
  for (int k = 0; k < 4; ++k) {
    const size_t comma = k < 3 ? s.find(',', from) : s.size();
    if (comma == std::string::npos || !parse_real(s.substr(from, comma - from), w[k]) ||
        !std::isfinite(w[k]))
      return false;
    from = comma + 1;
  }
  return w[1] > w[0] && w[3] > w[2];
}

int cmd_slice(int argc, char** argv) {
  std::string mesh, out;
  SliceOptions o;
  bool plane = false;
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--output" || a == "-o") {
      out = need_value(i, argc, argv);
    } else if (a == "--plane") {
      const std::string p = need_value(i, argc, argv);
      if (p.size() < 3 || p[1] != '=' || p[0] < 'x' || p[0] > 'z')
        throw InputError("--plane " + p, "expected x=VALUE, y=VALUE or z=VALUE");
      o.axis = p[0] - 'x';
      if (!parse_real(p.substr(2), o.value) || !std::isfinite(o.value))
        throw InputError("--plane " + p, "value must be a finite number");
      plane = true;
    } else if (a == "--window") {
      const std::string wv = need_value(i, argc, argv);
      if (!parse_window(wv, o.window))
        throw InputError("--window " + wv,
                         "expected four finite numbers U0,U1,V0,V1 with U0 < U1 and V0 < V1");
      o.has_window = true;
    } else if (a.rfind("--", 0) == 0) {
      throw InputError(a, "unknown option for slice");
    } else if (mesh.empty()) {
      mesh = a;
    } else {
      throw InputError(a, "unexpected argument (one mesh file)");
    }
  }
  if (mesh.empty() || out.empty() || !plane)
    throw InputError("slice", "needs MESH, --plane and --output FILE.svg");
  if (out.size() <= 4 || out.compare(out.size() - 4, 4, ".svg") != 0)
    throw InputError(out, "slice output must be .svg (it writes SVG)");
  const long n = write_slice_svg(read_mesh(mesh), o, out);
  std::fprintf(stderr, "%s: %ld cells cut\n", out.c_str(), n);
  return 0;
}

int cmd_shape(int argc, char** argv) {
  if (argc < 3) throw InputError("shape", "needs a NAME\n" + shape_help());
  std::string name = argv[2], out;
  std::map<std::string, double> params;
  for (int i = 3; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--output" || a == "-o") {
      out = need_value(i, argc, argv);
      continue;
    }
    auto eq = a.find('=');
    if (eq == std::string::npos) throw InputError(a, "expected key=value");
    double d = 0;
    if (!parse_real(a.substr(eq + 1), d)) throw InputError(a, "value must be a number");
    if (!params.emplace(a.substr(0, eq), d).second) throw InputError(a, "key given twice");
  }
  if (out.empty()) throw InputError("shape", "needs --output FILE.stl");
  if (out.size() <= 4 || out.compare(out.size() - 4, 4, ".stl") != 0)
    throw InputError(out, "shape output must be .stl");
  Triangulation t = make_shape(name, params);
  write_stl_binary(out, t.points, t.tris);
  std::fprintf(stderr, "%s: %zu triangles, %zu vertices\n", out.c_str(), t.tris.size(),
               t.points.size());
  return 0;
}

}  // namespace
}  // namespace prismesh

int main(int argc, char** argv) {
  exec_with_huge_page_malloc(argv);
  using namespace prismesh;
  install_interrupt_cleanup();
  // Under mpirun every rank but 0 fills the parts rank 0 sends it (core/ranks.h).
  try {
    if (start_ranks(&argc, &argv) > 0) return serve_parts();
  } catch (const Error& e) {
    std::fprintf(stderr, "prismesh: error: %s\n", e.what());
    return 1;
  }
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string cmd = argv[1];
  try {
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (cmd == "--version") {
      std::printf("prismesh %s\n", PRISMESH_VERSION);
      return 0;
    }
    if (cmd == "run") return cmd_run(argc, argv);
    if (cmd == "check") return cmd_check(argc, argv);
    if (cmd == "list") return cmd_list(argc, argv);
    if (cmd == "shape") return cmd_shape(argc, argv);
    if (cmd == "slice") return cmd_slice(argc, argv);
    std::fprintf(stderr, "prismesh: error: unknown command '%s'\n%s", cmd.c_str(), kUsage);
    return 2;
  } catch (const Error& e) {
    std::string msg = e.what();  // one line: the shape help's lines joined, control bytes shown
    for (auto& c : msg)
      if (c == '\n') c = ' ';
    std::fprintf(stderr, "prismesh: error: %s\n", escape_controls(msg).c_str());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "prismesh: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "prismesh: internal error: %s\n", e.what());
    return 3;
  }
}
