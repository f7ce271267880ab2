// prismesh — a constrained Delaunay triangulation in the plane, for the cut faces the fill's
// parts share (plane_cut.h): the cut's outline is given as segments (the seams where a cut plane
// leaves the parts' boundary, along its edges), its inside by the even-odd rule of those loops,
// and the points inside it are placed by the caller. TetGen's exact predicates (orient2d,
// incircle, of its libtet) decide every test, so a configuration the triangulation cannot make
// (a point on a segment, two segments crossing, a repeated point) is reported, not guessed:
// the cut is then made elsewhere or not at all.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/vec.h"

namespace prismesh {

class ConstrainedDelaunay {
 public:
  // The outline's points; `segments` index them and must close into loops.
  ConstrainedDelaunay(const std::vector<Vec2>& outline,
                      const std::vector<std::array<int, 2>>& segments);
  // Empty, or why the outline cannot be triangulated (then nothing else may be called).
  const std::string& failure() const { return failure_; }
  // Inserts p if it lies inside the outline (even-odd), keeping the segments; returns its index
  // (after the outline's points), or -1 where it lies outside or could not be inserted.
  int insert_inside(const Vec2& p);
  // The triangles inside the outline, counterclockwise, indexing the outline's points then the
  // inserted ones.
  std::vector<std::array<int, 3>> inside_triangles() const;

 private:
  struct Tri {
    std::array<int, 3> v;       // counterclockwise
    std::array<int, 3> n;       // the neighbour across the edge opposite v[k], or -1
    std::array<bool, 3> fixed;  // that edge is a segment
    bool inside = false, dead = false;
  };
  struct Edge {  // a directed boundary edge of a region being replaced, and what lies beyond it
    int a, b, tri, k;
    bool fixed;
  };
  bool insert(int id, int start, bool inside);
  int locate(const Vec2& p, int start) const;
  bool recover(int a, int b);
  void triangulate_chain(int a, int b, const std::vector<int>& chain,
                         std::vector<std::array<int, 3>>& out) const;
  bool replace(const std::vector<int>& dead, const std::vector<std::array<int, 3>>& fresh,
               bool inside);
  bool mark_inside();
  double orient(int a, int b, int c) const;
  double incircle(int a, int b, int c, int d) const;

  std::vector<Vec2> p_;  // the outline's points, inserted ones, then the three of the frame
  std::vector<Tri> t_;
  std::vector<int> vt_;  // a live triangle at each point
  size_t outline_ = 0;
  int last_ = 0;
  std::vector<int> stamp_;  // a Bowyer-Watson cavity's triangles, by epoch_
  int epoch_ = 0;
  std::string failure_;
};

}  // namespace prismesh
