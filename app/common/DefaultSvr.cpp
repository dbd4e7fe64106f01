#include "DefaultSvr.h"

#include "control/SvrFiles.h"

#include "resources/ResourceLocator.h"

namespace zmp::app {

std::optional<std::filesystem::path> defaultSvrModelPath() {
    return resources::ResourceLocator::forThisProgram().find("control/default-svr.model");
}

std::shared_ptr<control::SvrController>
loadSvrController(const std::filesystem::path& model,
                  const std::optional<std::filesystem::path>& scaling) {
    auto loaded = control::loadSvr(model, scaling);
    return std::make_shared<control::SvrController>(std::move(loaded.model),
                                                    std::move(loaded.scaling), loaded.features);
}

} // namespace zmp::app
