#pragma once

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string_view>

namespace zmp::control {

/// libsvm's regression machines: svm-train -s 3 (epsilon-SVR) and -s 4 (nu-SVR). Both predict
/// the same way; the type only records how the model was trained.
enum class SvmType { EpsilonSvr, NuSvr };
enum class KernelType { Linear, Polynomial, Rbf, Sigmoid };

/// libsvm's names ("epsilon_svr", "nu_svr"; "linear", "polynomial", "rbf", "sigmoid").
std::string_view toString(SvmType type);
std::string_view toString(KernelType type);
std::optional<SvmType> svmTypeFromString(std::string_view name);
std::optional<KernelType> kernelTypeFromString(std::string_view name);

/// libsvm's kernels: linear x.s; polynomial (gamma x.s + coef0)^degree;
/// rbf exp(-gamma |x - s|^2); sigmoid tanh(gamma x.s + coef0).
struct Kernel {
    KernelType type = KernelType::Rbf;
    int degree = 3;
    double gamma = 0.5;
    double coef0 = 0.0;
};

/// A trained support vector regression: f(x) = sum_i coef_i K(x, s_i) - rho.
/// Dense: feature j of every support vector in one contiguous column (an Eigen column-major
/// matrix), so that each step of the evaluation is a vectorised operation over all support
/// vectors: Eigen array expressions for the dot-product kernels, and for the RBF kernel one
/// fused pass (distance, exp, weighted sum) of SimdKernels.h, compiled for the widest vectors
/// the processor has. Immutable; predict() is thread-safe and allocates nothing (for models of
/// up to 64 features).
class SvrModel {
public:
    /// supportVectors: one row per support vector; feature j (0-based) is libsvm's index j + 1,
    /// and entries a sparse libsvm file leaves out are 0. Throws std::invalid_argument when the
    /// sizes disagree or a value is not finite.
    SvrModel(SvmType type, Kernel kernel, Eigen::MatrixXd supportVectors,
             Eigen::VectorXd coefficients, double rho, std::optional<double> probA = std::nullopt);

    /// The prediction for features x (x[j] is libsvm's index j + 1). As in libsvm, features the
    /// model does not have and features x does not give count as 0.
    double predict(std::span<const double> x) const;

    SvmType svmType() const { return type_; }
    const Kernel& kernel() const { return kernel_; }
    Eigen::Index supportVectorCount() const { return supportVectors_.rows(); }
    /// The highest feature index the model uses (its support vectors' width).
    Eigen::Index dimension() const { return supportVectors_.cols(); }
    const Eigen::MatrixXd& supportVectors() const { return supportVectors_; }
    const Eigen::VectorXd& coefficients() const { return coefficients_; }
    double rho() const { return rho_; }
    /// libsvm's Laplace scale of the residuals, when trained with -b 1 (unused for prediction).
    std::optional<double> probA() const { return probA_; }

private:
    SvmType type_;
    Kernel kernel_;
    Eigen::MatrixXd supportVectors_;
    Eigen::VectorXd coefficients_;
    double rho_;
    std::optional<double> probA_;
    double maxNorm_ = 0.0; ///< the largest support vector norm (bounds the RBF's arguments)
};

} // namespace zmp::control
