// prismesh — sizing regions of the inviscid fill (`tetgen_fill.regions`): boxes, cylinders and a
// wake behind the body where the user asks for a target edge length, graded out at the fill's
// grading. Like the sizing shells (sizing_shells.h) they reach TetGen as free points with
// targets (-m): the region's surface sampled at its size, and halos round it (the region grown
// by d, sampled at size + grading d) out to where the farfield's L takes over; TetGen
// interpolates the targets inside, as it does between the shells.
#pragma once
#include <string>
#include <vector>

#include "core/params.h"
#include "core/vec.h"

namespace prismesh {

enum class RegionKind { box, cylinder, wake };

// A region as the pipeline gives it, in model units.
struct RegionSpec {
  RegionKind kind = RegionKind::box;
  std::vector<double> coords;      // box: x0 y0 z0 x1 y1 z1; cylinder: its axis' ends and radius
  Vec3 direction = Vec3::UnitX();  // wake: downstream
  double length = 0, size = 0, growth = 0;
  std::string where;  // file:line of the entry, for messages
};

// The entries of `regions` (each checked, with file:line in its errors).
std::vector<RegionSpec> read_regions(Params& p);
// The key's documentation, for `prismesh list`.
extern const char* const regions_doc;

// A region placed in space: an orthonormal frame (origin o, axes u, v, w), w the length axis
// along which the target may grow (the wake's downstream direction). A box spans [0, a] x
// [0, b] x [0, length] in it; a cylinder has radius a about w over [0, length].
struct SizingRegion {
  RegionKind kind = RegionKind::box;
  Vec3 o, u, v, w;
  double a = 0, b = 0, length = 0, size = 0, growth = 0;

  // The target inside, at s along w (clamped to the region).
  double target(double s) const;
  // Euclidean distance of x from the region (0 inside), and the w coordinate of its nearest
  // point there.
  double distance(const Vec3& x, double* s = nullptr) const;
  // The size the region asks at x: its target there, graded out by `grading` per distance;
  // with no grading it asks nothing outside.
  double field(const Vec3& x, double grading) const;
  double volume() const;
  double area() const;
};

// The regions placed: boxes and cylinders where given; a wake starts where the envelope ends
// downstream and spans the envelope's extent across the direction (the body and its layers'
// shadow).
std::vector<SizingRegion> place_regions(const std::vector<RegionSpec>& specs,
                                        const std::vector<Vec3>& envelope);

// Free points of a region: its surface at its target, then halos at d = 4 size / grading and
// four times farther each, while their target stays below L (none without grading), appended
// with their targets.
void sample_region(const SizingRegion& r, double grading, double L, std::vector<Vec3>& points,
                   std::vector<double>& target);

}  // namespace prismesh
