#pragma once
// Owning handles for MuJoCo's C objects in tests: a model or data freed however the test ends.
#include <mujoco/mujoco.h>

#include <memory>

namespace wbtune::test {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

inline DataPtr make_data(const mjModel* model) { return DataPtr(mj_makeData(model)); }

}  // namespace wbtune::test
