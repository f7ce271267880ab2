// prismesh — stage outer_split: TetGen must see only triangles (paper Sec. II-F). Every layer
// cell with an exposed quad face (the outer-layer ridge hexes) is split at a Steiner point at its
// centroid: a pyramid on each unexposed quad, a tet on each triangle, and two tets on each
// exposed quad, so its other faces keep matching their neighbours (ALGORITHM.md Sec. 7, and the
// general mechanism of Sec. 9). Then the envelope, the exposed faces that are not wall, goes to
// the fill.
#include "core/errors.h"
#include "core/stage.h"
#include "plugins/outer_split/split_outer.h"

namespace prismesh {
namespace {

class OuterSplit : public Stage {
 public:
  explicit OuterSplit(Params&) {}
  std::vector<std::string> needs() const override { return {"layers"}; }
  std::vector<std::string> provides() const override { return {"envelope"}; }

  void run(Context& ctx) override {
    {
      auto fan = OpenMesh::getProperty<OpenMesh::EdgeHandle, EdgeFan>(ctx.surface, prop::edge_fan);
      long blended = 0;
      for (auto e : ctx.surface.edges()) blended += fan[e].blended();
      if (blended && !ctx.has.count("blends"))
        throw GeometryError(std::to_string(blended) +
                            " edges need blend elements but the pipeline has no 'blends' stage");
    }
    SplitCounts n = split_outer(ctx);
    ctx.report["outer_split"]["cells_split"] = Json(n.cells_split);
    ctx.report["outer_split"]["envelope_triangles"] = Json(n.envelope);
    ctx.out() << "      " << n.cells_split << " outer cells split; envelope of " << n.envelope
              << " triangles\n";
  }
};

}  // namespace

PRISMESH_STAGE(OuterSplit, "outer_split",
               "split layer cells with exposed quads so the envelope is all triangles");

}  // namespace prismesh
