// prismesh — the stage registry instance.
#include "core/stage.h"

namespace prismesh {

StageRegistry& stage_registry() {
  static StageRegistry r("stage");
  return r;
}

}  // namespace prismesh
