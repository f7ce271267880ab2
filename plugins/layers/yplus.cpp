// prismesh — the layers stage's y+ keys.
#include "plugins/layers/yplus.h"

#include <cmath>
#include <sstream>

namespace prismesh {

YplusRequest YplusRequest::read(Params& p, bool h1_given) {
  YplusRequest q;
  q.yplus =
      p.number_or_auto("yplus", "target y+ of the first layer (sets h1 from reynolds; not with h1)",
                       Range::positive());
  q.reynolds = p.number_or_auto(
      "reynolds", "Reynolds number per reference length (read_surface.reference_length), for yplus",
      Range::positive());
  q.velocity = p.number_or_auto("velocity",
                                "free-stream speed, with density and viscosity instead of reynolds",
                                Range::positive());
  q.density = p.number_or_auto("density", "fluid density, for yplus", Range::positive());
  q.viscosity = p.number_or_auto("viscosity", "dynamic viscosity, for yplus", Range::positive());
  const bool flow = q.velocity || q.density || q.viscosity;
  if (q.yplus && h1_given)
    p.fail("yplus", "and layers.h1 (at " + p.where("h1") + ") both set the first height: give one");
  if (q.reynolds && flow)
    p.fail("reynolds", "and velocity, density, viscosity both give the Reynolds number: give one");
  if (flow && !(q.velocity && q.density && q.viscosity))
    p.fail(
        q.velocity ? (q.density ? "density" : "velocity") : (q.density ? "density" : "viscosity"),
        "needs all three of velocity, density and viscosity");
  if (q.yplus && !q.reynolds && !flow)
    p.fail("yplus", "needs the flow: layers.reynolds, or velocity, density and viscosity");
  if (!q.yplus && (q.reynolds || flow))
    p.fail(q.reynolds ? "reynolds" : "velocity", "is only read with layers.yplus");
  return q;
}

double YplusRequest::re(double length) const {
  return reynolds ? *reynolds : *density * *velocity * length / *viscosity;
}

std::string YplusRequest::derived(double length) const {
  std::ostringstream s;
  s.precision(4);
  const double r = re(length);
  s << "h1 from y+ = " << *yplus << " at Re = " << r
    << " (White's Cf = 0.026 Re^-1/7 = " << skin_friction(r) << ")";
  return s.str();
}

}  // namespace prismesh
