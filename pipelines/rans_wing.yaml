# prismesh for a RANS wing (turbulent, wall-resolved: y+ about 1). The first height comes from the
# target y+ and the Reynolds number per reference length, by White's flat-plate skin friction
# (core/yplus.h; the run prints the h1 it chose): at Re = 3e6, y+ = 1 is h1 = 8.5e-6
# chord. The layers reach 0.02 chord (a turbulent boundary layer is about 0.37 Re^-0.2 of the
# chord thick at the trailing edge: 0.019 at Re = 3e6), growing by 1.2 (N follows).
#   build/bin/prismesh run pipelines/rans_wing.yaml --input wing.stl \
#     --set read_surface.reference_length=C
# Set the reference length to the wing's chord (in the surface's units): the default, the
# largest bounding-box extent, is the span of most wings. Or give the flow instead of reynolds:
# velocity, density and viscosity (Re = density velocity chord / viscosity).
stages:
  - read_surface:
      input: share/geometry/default.stl   # --input replaces it
      reference_length: 1                 # the wing's chord, in the surface's units
  - farfield: {D: 20, L: auto}
  - classify: {ridge_angle: 30}
  - normals: {}
  - smooth_normals: {}
  - layers:
      yplus: 1
      reynolds: 3e6                       # per reference chord
      r: 1.2
      H: 0.02                             # total height: 0.02 chord
  - blends: {}
  - outer_split: {}
  - collisions: {}
  - tetgen_fill: {grading: 0.2}
  - write:
      output: mesh.lb8.ugrid              # --output replaces it
  - report: {}
