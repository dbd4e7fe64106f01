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

// A sidecar without feature names (hand-written) means the paper's features; one naming
// others is refused rather than read as the ZMP's error.
SvrFeatures sidecarFeatures(const Sidecar& sidecar, const std::filesystem::path& path) {
    const auto first = sidecar.get("feature.1");
    const auto second = sidecar.get("feature.2");
    if (!first && !second) {
        return SvrFeatures::ZmpError;
    }
    const auto features = featuresNamed(first.value_or(""), second.value_or(""));
    if (!features) {
        throw InputError(path.string() + ": feature.1 '" + printable(first.value_or("")) +
                         "' and feature.2 '" + printable(second.value_or("")) +
                         "' are neither e_m, de_m (the ZMP's error) nor com_e_m, com_de_m "
                         "(the CoM's)");
    }
    return *features;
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
    LoadedSvr loaded{
        loadSvrModel(model), std::nullopt, std::nullopt, SvrFeatures::ZmpError, model, {}, {}};
    const std::filesystem::path sidecar = sidecarPathFor(model);
    std::error_code error;
    if (std::filesystem::exists(sidecar, error)) {
        loaded.sidecar = loadSidecar(sidecar);
        loaded.sidecarPath = sidecar;
        loaded.features = sidecarFeatures(*loaded.sidecar, sidecar);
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
                        const TrainerOptions& options, const std::filesystem::path& model,
                        const std::string& scaleFile) {
    Sidecar s;
    s.set("format", std::string(Sidecar::kFormat));
    s.set("model", model.filename().string());
    s.set("scale", scaleFile);
    const SvrFeatureNames features = featureNames(result.features);
    s.set("feature.1", std::string(features.error));
    s.set("feature.2", std::string(features.change));
    s.set("target", "correction_rad");
    s.set("training.source", samples.source);
    s.set("training.rows", std::to_string(samples.features.rows()));
    s.set("training.sha256", samples.sha256);
    const std::filesystem::path folder = std::filesystem::absolute(model).parent_path();
    for (std::size_t i = 0; i < samples.files.size(); ++i) {
        const std::string key = "training.file." + std::to_string(i + 1);
        const std::filesystem::path file =
            std::filesystem::absolute(samples.files[i].path).lexically_normal();
        s.set(key, file.lexically_relative(folder.lexically_normal()).generic_string());
        s.set(key + ".rows", std::to_string(samples.files[i].rows));
    }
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
                             const std::vector<std::filesystem::path>& inputs) {
    // svr train --output equal to --input truncated the training table.
    for (const auto& output : {model, scalePathFor(model), sidecarPathFor(model)}) {
        for (const std::filesystem::path& input : inputs) {
            refuseOutputOnInput(output, {input});
        }
    }
}

std::vector<std::filesystem::path> inputFiles(const ControlSamples& samples) {
    if (samples.files.empty()) {
        return {samples.source};
    }
    std::vector<std::filesystem::path> files;
    for (const SampleFile& file : samples.files) {
        files.push_back(file.path);
    }
    return files;
}

void saveTraining(const TrainingResult& result, const ControlSamples& samples,
                  const TrainerOptions& options, const std::filesystem::path& model) {
    const std::filesystem::path scale = scalePathFor(model);
    refuseTrainingOverInput(model, inputFiles(samples));
    saveSvrModel(result.model, model);
    if (result.scaling) {
        saveFeatureScaling(*result.scaling, scale);
    }
    saveSidecar(trainingSidecar(result, samples, options, model,
                                result.scaling ? scale.filename().string() : std::string()),
                sidecarPathFor(model));
}

} // namespace zmp::control
