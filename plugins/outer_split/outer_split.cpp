// prismesh — stage outer_split: TetGen must see only triangles (paper Sec. II-F). Every layer
// cell with one exposed quad face (the outer-layer ridge hexes) gets a pyramid standing on that
// quad, the paper's other option, where it crosses no envelope face; the rest are split at a
// Steiner point at their centroid: a pyramid on each unexposed quad, a tet on each triangle, and
// two tets on each exposed quad, so their other faces keep matching their neighbours
// (ALGORITHM.md Sec. 7, and the general mechanism of Sec. 9). Then the envelope, the exposed
// faces that are not wall, goes to the fill.
#include "core/errors.h"
#include "core/layers/split_outer.h"
#include "core/stage.h"

namespace prismesh {
namespace {

class OuterSplit : public Stage {
 public:
  explicit OuterSplit(Params& p) {
    cap_ = p.flag("cap", true,
                  "stand a pyramid on a cell's one exposed quad where it crosses no envelope "
                  "face; false: split every such cell at its centroid (the paper's counts)");
  }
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
    ctx.cap_outer = cap_;
    SplitCounts n = split_outer(ctx);
    ctx.report["outer_split"]["cells_capped"] = Json(n.cells_capped);
    ctx.report["outer_split"]["cells_split"] = Json(n.cells_split);
    ctx.report["outer_split"]["envelope_triangles"] = Json(n.envelope);
    ctx.out() << "      " << n.cells_capped << " outer cells capped, " << n.cells_split
              << " split; envelope of " << n.envelope << " triangles\n";
  }

 private:
  bool cap_;
};

}  // namespace

PRISMESH_STAGE(OuterSplit, "outer_split",
               "a pyramid on a layer cell's one exposed quad, other exposed quads split at a "
               "Steiner point: the envelope is all triangles (Sec. II-F)");

}  // namespace prismesh
