#pragma once

#include "control/SvrController.h"

#include <filesystem>
#include <memory>
#include <optional>

namespace zmp::app {

/// The default SVR controller shipped in resources/control/ (trained by
/// scripts/train-default-svr on the PD teacher's walk on the simulated robot), found by
/// resources::ResourceLocator ($ZMP_RESOURCES, the installed share/zmp-console, the source
/// tree). Nullopt when there is none.
std::optional<std::filesystem::path> defaultSvrModelPath();

/// Loads a model (and its scaling, found through its sidecar or given); throws control's
/// InputError / FileError.
std::shared_ptr<control::SvrController>
loadSvrController(const std::filesystem::path& model,
                  const std::optional<std::filesystem::path>& scaling = std::nullopt);

} // namespace zmp::app
