#pragma once

#include "control/FeatureScaling.h"
#include "control/Sidecar.h"
#include "control/SvrModel.h"
#include "control/SvrTrainer.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace zmp::control {

/// A model as trained here is three files side by side: MODEL (libsvm's format), MODEL.scale
/// (svm-scale -s's format) and MODEL.meta (the sidecar, naming the other two).
std::filesystem::path scalePathFor(const std::filesystem::path& model);
std::filesystem::path sidecarPathFor(const std::filesystem::path& model);

/// A model with what belongs to it.
struct LoadedSvr {
    SvrModel model;
    std::optional<FeatureScaling> scaling;
    std::optional<Sidecar> sidecar;
    /// What the model reads: the sidecar's feature.1 and feature.2; the ZMP's error without a
    /// sidecar (a model from svm-train, as the paper's).
    SvrFeatures features = SvrFeatures::ZmpError;
    std::filesystem::path modelPath;
    std::filesystem::path scalePath;   ///< empty without scaling
    std::filesystem::path sidecarPath; ///< empty without sidecar
};

/// Loads MODEL and its scaling: `scale` when given; otherwise the one MODEL.meta names (a
/// missing file it names is a FileError); otherwise none (a model from svm-train on unscaled
/// features). InputError for a malformed file, a sidecar naming features other than the ZMP's
/// or the CoM's pair, FileError for one that cannot be read.
LoadedSvr loadSvr(const std::filesystem::path& model,
                  const std::optional<std::filesystem::path>& scale = std::nullopt);

/// What the sidecar of a training says (docs/controller.md lists the keys). The files the
/// rows came from are named relative to `model`'s folder, so that the sidecar still names them
/// when the folder moves with its data.
Sidecar trainingSidecar(const TrainingResult& result, const ControlSamples& samples,
                        const TrainerOptions& options, const std::filesystem::path& model,
                        const std::string& scaleFile);

/// InputError when MODEL, MODEL.scale or MODEL.meta is one of `inputs` (links seen through).
void refuseTrainingOverInput(const std::filesystem::path& model,
                             const std::vector<std::filesystem::path>& inputs);
/// The files `samples` were read from: its CSV, or each of its files.
std::vector<std::filesystem::path> inputFiles(const ControlSamples& samples);

/// Writes MODEL, MODEL.scale (when the features were scaled) and MODEL.meta, each whole or not
/// at all (ReplacingFile); refuses first when one of them is the training table.
void saveTraining(const TrainingResult& result, const ControlSamples& samples,
                  const TrainerOptions& options, const std::filesystem::path& model);

} // namespace zmp::control
