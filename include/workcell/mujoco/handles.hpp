#pragma once

// Owning handles of MuJoCo's model and data, so that every early return and exception frees them.
#include <memory>

#include <mujoco/mujoco.h>

namespace workcell::mujoco {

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

/// Allocates an mjData for the model; never null: throws mujoco::Error with MuJoCo's reason
/// (e.g. "efc_AR_colind too large") when the buffers cannot be allocated.
DataPtr makeData(const mjModel* m);

/// Deep copy of a model; throws mujoco::Error if MuJoCo cannot allocate it.
ModelPtr copyModel(const mjModel* m);

}  // namespace workcell::mujoco
