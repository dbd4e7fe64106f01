#include "control/SvrFiles.h"

#include "control/Errors.h"
#include "control/SvrModelReader.h"
#include "control/SvrModelWriter.h"
#include "control/TextFile.h"
#include "control/TextInput.h"

#include <libsvm/svm.h>

namespace zmp::control {

namespace {

std::filesystem::path withSuffix(const std::filesystem::path& path, const char* suffix) {
    std::filesystem::path p = path;
    p += suffix;
    return p;
}

std::string joined(const std::vector<double>& values) {
    std::string text;
    for (const double v : values) {
        text += (text.empty() ? "" : ",") + formatShortest(v);
    }
    return text;
}

} // namespace

std::filesystem::path scalePathFor(const std::filesystem::path& model) {
    return withSuffix(model, ".scale");
}

std::filesystem::path sidecarPathFor(const std::filesystem::path& model) {
    return withSuffix(model, ".meta");
}

LoadedSvr loadSvr(const std::filesystem::path& model,
                  const std::optional<std::filesystem::path>& scale) {
    LoadedSvr loaded{loadSvrModel(model), std::nullopt, std::nullopt, model, {}, {}};
    const std::filesystem::path sidecar = sidecarPathFor(model);
    std::error_code error;
    if (std::filesystem::exists(sidecar, error)) {
        loaded.sidecar = loadSidecar(sidecar);
        loaded.sidecarPath = sidecar;
    }
    if (scale) {
        loaded.scalePath = *scale;
    } else if (loaded.sidecar) {
        const auto named = loaded.sidecar->get("scale");
        if (named && !named->empty()) {
            // The sidecar is a file anyone may hand over: it names a file beside the model,
            // never a path elsewhere (scale=/etc/passwd was read and quoted).
            const std::filesystem::path name(*named);
            if (name.has_parent_path() || name.is_absolute() || *named == "." || *named == "..") {
                throw InputError(sidecar.string() + ": scale '" + printable(*named) +
                                 "' must name a file in the model's folder, not a path");
            }
            loaded.scalePath = model.parent_path() / name;
        }
    }
    if (!loaded.scalePath.empty()) {
        loaded.scaling = loadFeatureScaling(loaded.scalePath);
    }
    return loaded;
}

Sidecar trainingSidecar(const TrainingResult& result, const ControlSamples& samples,
                        const TrainerOptions& options, const std::string& modelFile,
                        const std::string& scaleFile) {
    Sidecar s;
    s.set("format", std::string(Sidecar::kFormat));
    s.set("model", modelFile);
    s.set("scale", scaleFile);
    s.set("feature.1", "e_m");
    s.set("feature.2", "de_m");
    s.set("target", "correction_rad");
    s.set("training.source", samples.source);
    s.set("training.rows", std::to_string(samples.features.rows()));
    s.set("training.sha256", samples.sha256);
    s.set("svm_type", std::string(toString(result.model.svmType())));
    s.set("kernel", std::string(toString(options.kernel.type)));
    if (options.kernel.type == KernelType::Polynomial) {
        s.set("degree", std::to_string(options.kernel.degree));
    }
    if (options.kernel.type == KernelType::Polynomial ||
        options.kernel.type == KernelType::Sigmoid) {
        s.set("coef0", formatShortest(options.kernel.coef0));
    }
    s.set("c", formatShortest(result.chosen.c));
    s.set("epsilon_rad", formatShortest(result.chosen.epsilon));
    if (options.kernel.type != KernelType::Linear) {
        s.set("gamma", formatShortest(result.chosen.gamma));
    }
    s.set("selection", options.grid ? "cross-validation" : "given");
    if (options.grid) {
        s.set("cv.folds", std::to_string(result.folds));
        s.set("cv.folds_layout", "contiguous");
        s.set("grid.c", joined(options.grid->c));
        s.set("grid.epsilon_rad", joined(options.grid->epsilon));
        if (options.kernel.type != KernelType::Linear) {
            s.set("grid.gamma", joined(options.grid->gamma));
        }
        for (const GridPoint& p : result.grid) {
            if (p.parameters.c == result.chosen.c &&
                p.parameters.epsilon == result.chosen.epsilon &&
                p.parameters.gamma == result.chosen.gamma) {
                s.set("cv.mse_rad2", formatShortest(p.cvMse_rad2));
            }
        }
    }
    s.set("training.rmse_rad", formatShortest(result.trainingRmse_rad));
    s.set("support_vectors", std::to_string(result.model.supportVectorCount()));
    s.set("libsvm.tolerance_rad", formatShortest(result.tolerance_rad));
    s.set("libsvm.shrinking", options.shrinking ? "1" : "0");
    s.set("libsvm.version",
          std::to_string(libsvm_version / 100) + "." + std::to_string(libsvm_version % 100));
    return s;
}

void refuseTrainingOverInput(const std::filesystem::path& model,
                             const std::filesystem::path& input) {
    // svr train --output equal to --input truncated the training table.
    for (const auto& output : {model, scalePathFor(model), sidecarPathFor(model)}) {
        refuseOutputOnInput(output, {input});
    }
}

void saveTraining(const TrainingResult& result, const ControlSamples& samples,
                  const TrainerOptions& options, const std::filesystem::path& model) {
    const std::filesystem::path scale = scalePathFor(model);
    refuseTrainingOverInput(model, samples.source);
    saveSvrModel(result.model, model);
    if (result.scaling) {
        saveFeatureScaling(*result.scaling, scale);
    }
    saveSidecar(trainingSidecar(result, samples, options, model.filename().string(),
                                result.scaling ? scale.filename().string() : std::string()),
                sidecarPathFor(model));
}

} // namespace zmp::control
