// prismesh — stage write: validates the mesh (the same checks as `prismesh check`, plus wall =
// input surface) and writes it; nothing is written unless the mesh is valid. The files are
// written as temporaries beside the check (both read the finished mesh only: the write of a
// large binary mesh is as long as half the check, and both come after TetGen, where nothing else
// can overlap them), and the pipeline renames them into place with the report's when the run is
// done (Context::outputs).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <sstream>
#include <thread>

#include "core/errors.h"
#include "core/io/mesh_file.h"
#include "core/layers/halve.h"
#include "core/mesh_check.h"
#include "core/stage.h"

namespace prismesh {
namespace {

class Write : public Stage {
 public:
  explicit Write(Params& p) {
    outputs_ = p.texts(
        "output", {"mesh.lb8.ugrid"},
        "mesh file(s): .ugrid, .lb8.ugrid, .b8.ugrid (+ .mapbc), .msh, .vtu, .su2, .cgns, or an "
        "OpenFOAM case's constant/polyMesh directory");
    for (const auto& o : outputs_) {
      try {
        mesh_format(o);
      } catch (const InputError& e) {
        p.fail("output", std::string("has an unknown mesh format: ") + o);
      }
    }
    where_ = p.where("output");
  }
  std::vector<std::string> needs() const override { return {"volume"}; }
  std::vector<std::string> provides() const override { return {"written"}; }
  std::vector<Destination> writes() const override {
    std::vector<Destination> d;
    for (const auto& o : outputs_) {
      const std::vector<std::string> files = mesh_files(o);
      d.push_back({files[0], where_, "mesh"});
      for (size_t k = 1; k < files.size(); ++k)
        d.push_back({files[k], where_, "boundary-condition file of " + o});
    }
    return d;
  }

  void run(Context& ctx) override {
    halve_layers(ctx);  // a half model's, where no fill did (core/layers/halve.h)
    const std::vector<std::array<Vec3, 3>> wall = wall_triangles(ctx);
    CheckOptions opt;
    opt.surface = &wall;
    std::exception_ptr write_error;
    std::atomic<size_t> writing{1};  // 1 + the output being written; 0 once all are
    std::atomic<bool> checking{true};
    if (ctx.progress)
      ctx.progress->watch([&, n = outputs_.size()] {
        const size_t k = writing;
        std::string s = checking ? "validating" : "";
        if (k > 0 && k <= n)
          s += (s.empty() ? "" : "; ") + std::string("writing ") + outputs_[k - 1] +
               (n > 1 ? " (" + std::to_string(k) + " of " + std::to_string(n) + ")" : "");
        return s;
      });
    struct Unwatch {  // before `writing` and `checking` go
      Context& ctx;
      ~Unwatch() {
        if (ctx.progress) ctx.progress->watch(nullptr);
      }
    } unwatch{ctx};
    std::thread writer([&] {
      try {
        for (const auto& o : outputs_) write_mesh(ctx.mesh, o, ctx.outputs), ++writing;
      } catch (...) {
        write_error = std::current_exception();
      }
      writing = 0;
    });
    struct Join {  // the writer is joined however the check ends
      std::thread& t;
      ~Join() { t.join(); }
    };
    const auto t0 = std::chrono::steady_clock::now();
    CheckResult r;
    double check_s = 0;
    {
      Join join{writer};
      r = check_rest(ctx.mesh, std::move(ctx.checked), opt);
      check_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      checking = false;
    }
    ctx.checked = CheckPart{};
    ctx.check = r;
    Json& j = ctx.report["check"];
    j["valid"] = Json(r.ok);
    j["min_scaled_jacobian"] = Json(r.min_scaled_jacobian);
    j["cell_volume"] = Json(r.cell_volume);
    j["boundary_volume"] = Json(r.boundary_volume);
    j["seconds"] = Json(check_s);
    j["neighbour_pairs"] = Json(static_cast<long>(r.neighbour_pairs));  // faces paired by claims
    if (!r.ok) {
      std::ostringstream s;
      s << "mesh failed validation, nothing written: " << r.failures.front();
      if (r.failures.size() > 1) s << " (and " << r.failures.size() - 1 << " more)";
      throw GeometryError(s.str());
    }
    char buf[128];
    std::snprintf(buf, sizeof buf,
                  "valid: min scaled Jacobian %.4f, volume %.10g (checked in %.2f s)",
                  r.min_scaled_jacobian, r.cell_volume, check_s);
    ctx.out() << "      " << buf << "\n";
    if (write_error) std::rethrow_exception(write_error);
    Json files = Json::array();
    for (const auto& o : outputs_) files.push_back(o);
    ctx.report["outputs"] = files;
  }

 private:
  std::vector<std::string> outputs_;
  std::string where_;
};

}  // namespace

PRISMESH_STAGE(Write, "write",
               "validate (as prismesh check, and wall = input), then write "
               ".ugrid/.lb8.ugrid/.b8.ugrid/.msh/.vtu/.su2/.cgns or a polyMesh directory by name; "
               "all outputs or none");

}  // namespace prismesh
