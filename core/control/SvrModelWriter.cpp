#include "control/SvrModelWriter.h"

#include "control/TextFile.h"
#include "control/TextInput.h"

namespace zmp::control {

std::string svrModelText(const SvrModel& model) {
    const Kernel& kernel = model.kernel();
    std::string text;
    text += "svm_type " + std::string(toString(model.svmType())) + "\n";
    text += "kernel_type " + std::string(toString(kernel.type)) + "\n";
    if (kernel.type == KernelType::Polynomial) {
        text += "degree " + std::to_string(kernel.degree) + "\n";
    }
    if (kernel.type != KernelType::Linear) {
        text += "gamma " + formatExact(kernel.gamma) + "\n";
    }
    if (kernel.type == KernelType::Polynomial || kernel.type == KernelType::Sigmoid) {
        text += "coef0 " + formatExact(kernel.coef0) + "\n";
    }
    text += "nr_class 2\n";
    text += "total_sv " + std::to_string(model.supportVectorCount()) + "\n";
    text += "rho " + formatExact(model.rho()) + "\n";
    if (model.probA()) {
        text += "probA " + formatExact(*model.probA()) + "\n";
    }
    text += "SV\n";
    const Eigen::MatrixXd& vectors = model.supportVectors();
    for (Eigen::Index i = 0; i < vectors.rows(); ++i) {
        text += formatExact(model.coefficients()(i)) + " ";
        for (Eigen::Index j = 0; j < vectors.cols(); ++j) {
            if (vectors(i, j) != 0.0) {
                text += std::to_string(j + 1) + ":" + formatExact(vectors(i, j)) + " ";
            }
        }
        text += "\n";
    }
    return text;
}

void saveSvrModel(const SvrModel& model, const std::filesystem::path& path) {
    writeTextFile(path, svrModelText(model));
}

} // namespace zmp::control
