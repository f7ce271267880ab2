# prismesh with a swapped blend template: the default pipeline, but convex ridges get no fan,
# one blend prism or hex per layer across each ridge (convex_convex_ridge/single_hex): fewer,
# coarser blend cells. Any class's template is chosen the same way (`prismesh list` names them
# and their keys), with parameters where a template has them, e.g.
#   {convex_convex_ridge: {template: fan, width: 0.5}}   # fans twice as fine
stages:
  - read_surface:
      input: share/geometry/default.stl   # --input replaces it
  - farfield: {D: 20, L: auto}
  - classify: {ridge_angle: 30}
  - normals:
      templates:
        convex_convex_ridge: single_hex
  - smooth_normals: {}
  - layers: {h1: auto, r: auto, N: auto, H: auto}
  - blends: {}
  - outer_split: {}
  - collisions: {}
  - tetgen_fill: {grading: 0.2}
  - write:
      output: mesh.lb8.ugrid              # --output replaces it
  - report: {}
