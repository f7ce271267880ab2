# prismesh default pipeline: push-button. Every value marked auto is derived from the geometry
# (chord = largest bounding-box extent) and printed when the stage runs.
stages:
  - read_surface:
      input: share/geometry/default.stl   # --input replaces it
  - farfield:
      D: 20                               # chords from the wall's bounding box (the box needs
                                          # only the wall: TetGen can start before collisions)
      L: auto                             # D chord / 8
  - classify:
      ridge_angle: 30                     # degrees; convex edges turning more are ridges
  - normals:
      templates: {}                       # per node class, e.g. {convex_convex_ridge: single_hex}
  - smooth_normals: {}
  - layers:
      h1: auto                            # 1e-4 chord (raised where long wall edges need
                                          # it for the first cells' aspect ratio)
      r: auto                             # 1.2, adjusted so the total height is H
      N: auto
      H: auto                             # 0.01 chord
  - blends: {}
  - outer_split: {}
  - collisions: {}                        # folds smoothed; fronts that meet reduced, a gap kept
  - tetgen_fill:
      grading: 0.2                        # edge length per distance from the wall, set on
                                          # boxes of points round it (0: none)
  - write:
      output: mesh.lb8.ugrid              # --output replaces it
  - report: {}
