# prismesh for a laminar, low-Reynolds body (Re ~ 100-1000 per reference length). A laminar
# boundary layer is about 5 / sqrt(Re) of the length thick (Blasius: 0.16 at Re = 1000, 0.5 at
# Re = 100), far thicker than the default's 0.01, so the layers here are given in reference lengths:
# `read_surface.reference_length` is that length (1 here, in the surface's units; set it to
# your body's), H = 0.15 of it covers the layer at Re = 1000, h1 = 0.002 of it
# resolves the wall gradient, r = 1.1 keeps the layers smooth (N follows). Where the body's own
# geometry is thinner than H (concave corners, gaps), the collisions stage lowers the layers
# there and the report says where.
stages:
  - read_surface:
      input: share/geometry/default.stl   # --input replaces it
      reference_length: 1                 # in the surface's units
  - farfield: {D: 20, L: auto}
  - classify: {ridge_angle: 30}
  - normals: {}
  - smooth_normals: {}
  - layers:
      h1: 0.002                           # first height: 0.002 reference length
      r: 1.1
      H: 0.15                             # total height: 0.15 reference length (Re ~ 1000)
  - blends: {}
  - outer_split: {}
  - collisions: {}
  - tetgen_fill: {grading: 0.2}
  - write:
      output: mesh.lb8.ugrid              # --output replaces it
  - report: {}
