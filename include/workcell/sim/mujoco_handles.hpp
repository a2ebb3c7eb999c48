#pragma once

#include <memory>

#include <mujoco/mujoco.h>

namespace workcell::sim {

/// Deleter releasing an mjModel with mj_deleteModel.
struct ModelDeleter {
  /// Frees the model (null is ignored).
  void operator()(mjModel* m) const noexcept {
    if (m != nullptr) mj_deleteModel(m);
  }
};

/// Deleter releasing an mjData with mj_deleteData.
struct DataDeleter {
  /// Frees the data (null is ignored).
  void operator()(mjData* d) const noexcept {
    if (d != nullptr) mj_deleteData(d);
  }
};

/// Owning handle of a compiled MuJoCo model.
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
/// Owning handle of a MuJoCo simulation state.
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Allocates an mjData for the model, wrapped in a DataPtr.
inline DataPtr makeData(const mjModel* m) { return DataPtr(mj_makeData(m)); }

}  // namespace workcell::sim
