// prismesh — the stage interface and the stage registry. A stage reads and validates its YAML
// parameters in its constructor (before any meshing starts) and does its work in run().
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/context.h"
#include "core/io/destinations.h"
#include "core/params.h"
#include "core/registry.h"

namespace prismesh {

class Stage {
 public:
  virtual ~Stage() = default;
  virtual void run(Context& ctx) = 0;
  // Called once, before the first stage after which everything this stage needs is present
  // (when that is not the stage just before it), to start work that need not wait for the
  // stages in between: tetgen_fill starts TetGen there. run() must give the same result either
  // way, discarding what was started on data that changed since.
  virtual void ahead(Context&) {}
  // Named data this stage needs on the context, and what it provides (checked at load time).
  virtual std::vector<std::string> needs() const { return {}; }
  virtual std::vector<std::string> provides() const { return {}; }
  // Files this stage will write and read, checked before the run starts (destinations.h):
  // the run's outputs are committed together when its last stage is done (Context::outputs).
  virtual std::vector<Destination> writes() const { return {}; }
  virtual std::vector<Source> reads() const { return {}; }
};

using StageFactory = std::function<std::unique_ptr<Stage>(Params&)>;
using StageRegistry = Registry<StageFactory>;
StageRegistry& stage_registry();

}  // namespace prismesh

// One line per stage, in its source file: PRISMESH_STAGE(ReadSurface, "read_surface", "...");
#define PRISMESH_STAGE(Type, stage_name, description)                                    \
  static const bool prismesh_stage_registered_##Type = ::prismesh::stage_registry().add( \
      {stage_name, description, __FILE__, __LINE__,                                      \
       [](::prismesh::Params& p) -> std::unique_ptr<::prismesh::Stage> {                 \
         return std::make_unique<Type>(p);                                               \
       }})
