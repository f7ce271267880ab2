// prismesh — emitting every blend element (shared by the blends and heights stages).
#pragma once
#include "core/context.h"

namespace prismesh {

struct BlendCounts {
  long edges = 0, corners = 0, cells = 0;
};
BlendCounts emit_blends(Context& ctx);

}  // namespace prismesh
