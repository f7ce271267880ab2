# prismesh default pipeline: push-button. Every value marked auto is derived from the geometry
# and printed when the stage runs; relative sizes are multiples of the reference length
# (read_surface.reference_length, else the largest bounding-box extent: a wing's span).
stages:
  - read_surface:
      input: share/geometry/default.stl   # --input replaces it
  - farfield:
      D: 20                               # reference lengths from the wall's box (the box needs
                                          # only the wall: TetGen can start before collisions)
      L: auto                             # D reference length / 8
  - classify:
      ridge_angle: 30                     # degrees; convex edges turning more are ridges
  - normals:
      templates: {}                       # per node class, e.g. {convex_convex_ridge: single_hex}
  - smooth_normals: {}
  - layers:
      h1: auto                            # 1e-4 reference length (raised where long edges need
                                          # it for the first cells' aspect ratio)
      r: auto                             # 1.2, adjusted so the total height is H
      N: auto
      H: auto                             # 0.01 reference length
  - blends: {}
  - outer_split: {}
  - collisions: {}                        # folds smoothed; fronts that meet reduced, a gap kept
  - tetgen_fill:
      grading: 0.2                        # edge length per distance from the wall, set on
                                          # boxes of points round it (0: none)
  - write:
      output: mesh.lb8.ugrid              # --output replaces it
  - report: {}
