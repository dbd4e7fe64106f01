#include "DefaultSvr.h"

#include "control/SvrFiles.h"

#include <QCoreApplication>

#include <cstdlib>

namespace zmp::app {

std::optional<std::filesystem::path> defaultSvrModelPath() {
    std::vector<std::filesystem::path> folders;
    if (const char* env = std::getenv("ZMP_RESOURCES")) {
        folders.emplace_back(env);
    }
    folders.emplace_back(ZMP_SOURCE_RESOURCES);
    if (QCoreApplication::instance()) {
        folders.emplace_back(QCoreApplication::applicationDirPath().toStdString() +
                             "/../share/zmp-console");
    }
    for (const auto& folder : folders) {
        const auto model = folder / "control" / "default-svr.model";
        std::error_code ec;
        if (std::filesystem::is_regular_file(model, ec)) {
            return model;
        }
    }
    return std::nullopt;
}

std::shared_ptr<control::SvrController>
loadSvrController(const std::filesystem::path& model,
                  const std::optional<std::filesystem::path>& scaling) {
    auto loaded = control::loadSvr(model, scaling);
    return std::make_shared<control::SvrController>(std::move(loaded.model),
                                                    std::move(loaded.scaling));
}

} // namespace zmp::app
