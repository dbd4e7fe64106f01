#pragma once

#include "control/SvrModel.h"
#include "control/SvrTrainer.h"

#include <Eigen/Core>
#include <libsvm/svm.h>

#include <memory>
#include <vector>

namespace zmp::control {

/// The rows as libsvm's sparse nodes, every feature written (zeros too), each row ended by -1.
/// Read-only once built, so that workers may share it (svm_train does not write the nodes).
class LibsvmRows {
public:
    explicit LibsvmRows(const Eigen::MatrixXd& features);
    svm_node* row(Eigen::Index i) { return &nodes_[static_cast<std::size_t>(i * (width_ + 1))]; }
    Eigen::Index rows() const { return rows_; }

private:
    Eigen::Index rows_;
    Eigen::Index width_;
    std::vector<svm_node> nodes_;
};

struct LibsvmModelDeleter {
    void operator()(svm_model* model) const { svm_free_and_destroy_model(&model); }
};
/// A model from svm_train; it refers to its problem's nodes, which must outlive it.
using LibsvmModel = std::unique_ptr<svm_model, LibsvmModelDeleter>;

/// libsvm's parameters for an epsilon-SVR with these options and hyperparameters.
svm_parameter libsvmParameter(const TrainerOptions& options, const HyperParameters& p,
                              double tolerance);

/// A libsvm model trained in memory as our dense model.
SvrModel toSvrModel(const svm_model& trained, const TrainerOptions& options, double gamma);

/// libsvm's console output off: a process-wide setting of libsvm, set before any worker starts.
void silenceLibsvm();

} // namespace zmp::control
