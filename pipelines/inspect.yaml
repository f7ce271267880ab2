# prismesh inspect: read and check the wall, find its ridges and node classes (Table 1) and the
# growth directions, and report them, without meshing: the first look at a new surface.
#   build/bin/prismesh run pipelines/inspect.yaml --input body.stl --report body.json
# The report's classification.node_classes counts each class; normals.fallbacks lists the nodes
# where a blend template found no configuration (they get one normal). A bad surface fails here
# with the same one-line error a full run gives.
stages:
  - read_surface:
      input: share/geometry/default.stl   # --input replaces it
  - classify:
      ridge_angle: 30                     # degrees; convex edges turning more are ridges
  - normals: {}
  - report: {}
