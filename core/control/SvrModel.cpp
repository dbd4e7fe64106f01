#include "control/SvrModel.h"

#include "control/SimdKernels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace zmp::control {

namespace {

constexpr std::array<std::pair<SvmType, std::string_view>, 2> kSvmTypeNames{{
    {SvmType::EpsilonSvr, "epsilon_svr"},
    {SvmType::NuSvr, "nu_svr"},
}};

constexpr std::array<std::pair<KernelType, std::string_view>, 4> kKernelNames{{
    {KernelType::Linear, "linear"},
    {KernelType::Polynomial, "polynomial"},
    {KernelType::Rbf, "rbf"},
    {KernelType::Sigmoid, "sigmoid"},
}};

template <typename Enum, std::size_t N>
std::string_view nameOf(const std::array<std::pair<Enum, std::string_view>, N>& names, Enum value) {
    for (const auto& [v, name] : names) {
        if (v == value) {
            return name;
        }
    }
    return "?";
}

template <typename Enum, std::size_t N>
std::optional<Enum> valueOf(const std::array<std::pair<Enum, std::string_view>, N>& names,
                            std::string_view name) {
    for (const auto& [v, n] : names) {
        if (n == name) {
            return v;
        }
    }
    return std::nullopt;
}

// Support vectors are evaluated in blocks that fit in L1 cache, so the kernel values of a block
// live in a fixed array on the stack: no allocation per prediction.
constexpr Eigen::Index kBlock = 256;
using Block = Eigen::Array<double, kBlock, 1>;

// libsvm's powi: exponentiation by squaring, kept identical so that polynomial kernels agree
// with libsvm to the last bit.
template <typename Values> void raiseToPower(Values&& base, int degree) {
    Block power;
    auto ret = power.head(base.size());
    ret.setOnes();
    for (int t = degree; t > 0; t /= 2) {
        if (t % 2 == 1) {
            ret *= base;
        }
        base *= base;
    }
    base = ret;
}

} // namespace

std::string_view toString(SvmType type) {
    return nameOf(kSvmTypeNames, type);
}
std::string_view toString(KernelType type) {
    return nameOf(kKernelNames, type);
}
std::optional<SvmType> svmTypeFromString(std::string_view name) {
    return valueOf(kSvmTypeNames, name);
}
std::optional<KernelType> kernelTypeFromString(std::string_view name) {
    return valueOf(kKernelNames, name);
}

SvrModel::SvrModel(SvmType type, Kernel kernel, Eigen::MatrixXd supportVectors,
                   Eigen::VectorXd coefficients, double rho, std::optional<double> probA)
    : type_(type)
    , kernel_(kernel)
    , supportVectors_(std::move(supportVectors))
    , coefficients_(std::move(coefficients))
    , rho_(rho)
    , probA_(probA) {
    if (coefficients_.size() != supportVectors_.rows()) {
        throw std::invalid_argument("SvrModel: " + std::to_string(coefficients_.size()) +
                                    " coefficients for " + std::to_string(supportVectors_.rows()) +
                                    " support vectors");
    }
    if (!supportVectors_.allFinite() || !coefficients_.allFinite() || !std::isfinite(rho_) ||
        !std::isfinite(kernel_.gamma) || !std::isfinite(kernel_.coef0) ||
        (probA_ && !std::isfinite(*probA_))) {
        throw std::invalid_argument("SvrModel: a value is not finite");
    }
    if (kernel_.degree < 0) {
        throw std::invalid_argument("SvrModel: negative polynomial degree");
    }
    // Slightly enlarged so that rounding cannot make it fall short of a norm.
    maxNorm_ =
        supportVectors_.rows() == 0 ? 0.0 : supportVectors_.rowwise().norm().maxCoeff() * 1.000001;
}

double SvrModel::predict(std::span<const double> x) const {
    const Eigen::Index count = supportVectors_.rows();
    const Eigen::Index width = supportVectors_.cols();
    const Eigen::Index shared = std::min(width, static_cast<Eigen::Index>(x.size()));
    if (kernel_.type == KernelType::Rbf) {
        // Features beyond the model's width add x^2 to every squared distance.
        double beyond = 0.0;
        for (std::size_t j = static_cast<std::size_t>(shared); j < x.size(); ++j) {
            beyond += x[j] * x[j];
        }
        const RbfTerms terms{supportVectors_.data(),
                             static_cast<std::size_t>(count),
                             static_cast<std::size_t>(width),
                             coefficients_.data(),
                             kernel_.gamma,
                             maxNorm_};
        return rbfWeightedSum(terms, x.first(static_cast<std::size_t>(shared)), beyond) - rho_;
    }
    double sum = 0.0;
    Block values;
    for (Eigen::Index begin = 0; begin < count; begin += kBlock) {
        const Eigen::Index size = std::min(kBlock, count - begin);
        // Dot products summed in feature order, as libsvm sums them; features x does not give
        // contribute nothing.
        auto k = values.head(size);
        k.setZero();
        for (Eigen::Index j = 0; j < shared; ++j) {
            k += supportVectors_.col(j).segment(begin, size).array() *
                 x[static_cast<std::size_t>(j)];
        }
        switch (kernel_.type) {
        case KernelType::Polynomial:
            k = kernel_.gamma * k + kernel_.coef0;
            raiseToPower(k, kernel_.degree);
            break;
        case KernelType::Sigmoid:
            k = (kernel_.gamma * k + kernel_.coef0).unaryExpr([](double v) {
                return std::tanh(v);
            });
            break;
        default: // linear: the dot product itself
            break;
        }
        sum += (coefficients_.segment(begin, size).array() * k).sum();
    }
    return sum - rho_;
}

} // namespace zmp::control
