#pragma once
// MuJoCo's model and data, owned (RAII), loaded from MJCF text held in memory (no file).

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace zmp::sim {

/// The simulator could not be built or run (MuJoCo refused the model, a name is missing).
class SimError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles MJCF text; throws SimError with MuJoCo's message when it refuses it.
ModelPtr loadMjcf(std::string_view xml);

/// The id of the named object of `type` (mjOBJ_JOINT, ...); throws SimError when absent.
int objectId(const mjModel& model, mjtObj type, const std::string& name);

} // namespace zmp::sim
