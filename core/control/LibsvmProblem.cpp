#include "control/LibsvmProblem.h"

#include <algorithm>

namespace zmp::control {

namespace {

void quiet(const char*) {}

} // namespace

LibsvmRows::LibsvmRows(const Eigen::MatrixXd& features)
    : rows_(features.rows())
    , width_(features.cols())
    , nodes_(static_cast<std::size_t>(features.rows() * (width_ + 1))) {
    for (Eigen::Index i = 0; i < features.rows(); ++i) {
        svm_node* row = this->row(i);
        for (Eigen::Index j = 0; j < width_; ++j) {
            row[j] = {static_cast<int>(j + 1), features(i, j)};
        }
        row[width_] = {-1, 0.0};
    }
}

svm_parameter libsvmParameter(const TrainerOptions& options, const HyperParameters& p,
                              double tolerance) {
    svm_parameter param{};
    param.svm_type = EPSILON_SVR;
    switch (options.kernel.type) {
    case KernelType::Linear:
        param.kernel_type = LINEAR;
        break;
    case KernelType::Polynomial:
        param.kernel_type = POLY;
        break;
    case KernelType::Rbf:
        param.kernel_type = RBF;
        break;
    case KernelType::Sigmoid:
        param.kernel_type = SIGMOID;
        break;
    }
    param.degree = options.kernel.degree;
    param.gamma = p.gamma;
    param.coef0 = options.kernel.coef0;
    param.cache_size = options.cacheSize_mb;
    param.eps = tolerance;
    param.C = p.c;
    param.p = p.epsilon;
    param.nu = 0.5;
    param.shrinking = options.shrinking ? 1 : 0;
    param.probability = 0; // no rand(): a training is a pure function of its rows
    return param;
}

SvrModel toSvrModel(const svm_model& trained, const TrainerOptions& options, double gamma) {
    Eigen::Index width = 0;
    for (int i = 0; i < trained.l; ++i) {
        for (const svm_node* node = trained.SV[i]; node->index != -1; ++node) {
            width = std::max<Eigen::Index>(width, node->index);
        }
    }
    Eigen::MatrixXd vectors = Eigen::MatrixXd::Zero(trained.l, width);
    Eigen::VectorXd coefficients(trained.l);
    for (int i = 0; i < trained.l; ++i) {
        for (const svm_node* node = trained.SV[i]; node->index != -1; ++node) {
            vectors(i, node->index - 1) = node->value;
        }
        coefficients(i) = trained.sv_coef[0][i];
    }
    Kernel kernel = options.kernel;
    kernel.gamma = options.kernel.type == KernelType::Linear ? 0.0 : gamma;
    return SvrModel(SvmType::EpsilonSvr, kernel, std::move(vectors), std::move(coefficients),
                    trained.rho[0]);
}

void silenceLibsvm() {
    svm_set_print_string_function(&quiet);
}

} // namespace zmp::control
