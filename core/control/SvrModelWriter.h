#pragma once

#include "control/SvrModel.h"

#include <filesystem>
#include <string>

namespace zmp::control {

/// The model in libsvm's text format, as svm_save_model writes it (so svm-predict and
/// svm_load_model read it), except that support vector values get 17 significant digits where
/// libsvm writes 8: the file then predicts exactly what the model in memory predicts.
/// Zero entries of the support vectors are left out, as in libsvm's sparse format.
std::string svrModelText(const SvrModel& model);

/// Writes svrModelText(model) to `path`; FileError on failure.
void saveSvrModel(const SvrModel& model, const std::filesystem::path& path);

} // namespace zmp::control
