// prismesh — what every MPI rank but rank 0 does (core/ranks.h): it takes the parts rank 0
// sends (TetgenJob on that rank), fills each in a TetGen worker process of its own, as many at
// once as rank 0 sends, and sends back each worker's end and mesh; a part rank 0 cancels is
// killed. It returns when rank 0 says stop (at its exit).
#pragma once

namespace prismesh {

int serve_parts();

}  // namespace prismesh
