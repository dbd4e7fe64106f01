// Our model reader and evaluator against libsvm itself: models trained by libsvm's svm_train in
// the test, saved by svm_save_model, then predicted by libsvm's svm_predict (the oracle) and by
// ours from the same file, for every kernel and both regression types.
#include "control/SvrModelReader.h"
#include "control/SvrModelWriter.h"

#include <QTemporaryDir>
#include <QtTest>

#include <libsvm/svm.h>

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

using namespace zmp::control;

namespace {

void quiet(const char*) {}

// Sparse rows as libsvm wants them; `dense` keeps the same values with zeros filled in.
struct Rows {
    std::vector<std::vector<svm_node>> sparse;
    std::vector<std::vector<double>> dense;
};

Rows randomRows(int count, int width, double range, double zeroChance, std::mt19937& random) {
    std::uniform_real_distribution<double> value(-range, range);
    std::bernoulli_distribution zero(zeroChance);
    Rows rows;
    for (int i = 0; i < count; ++i) {
        std::vector<svm_node> nodes;
        std::vector<double> dense(static_cast<std::size_t>(width), 0.0);
        for (int j = 0; j < width; ++j) {
            if (!zero(random)) {
                dense[static_cast<std::size_t>(j)] = value(random);
                nodes.push_back({j + 1, dense[static_cast<std::size_t>(j)]});
            }
        }
        nodes.push_back({-1, 0.0});
        rows.sparse.push_back(std::move(nodes));
        rows.dense.push_back(std::move(dense));
    }
    return rows;
}

// A smooth nonlinear target, so that every kernel keeps many support vectors.
double target(const std::vector<double>& x) {
    double y = 0.0;
    for (std::size_t j = 0; j < x.size(); ++j) {
        y += std::sin(1.7 * x[j] + 0.3 * static_cast<double>(j)) + 0.2 * x[j] * x[j];
    }
    return y;
}

struct ModelDeleter {
    void operator()(svm_model* m) const { svm_free_and_destroy_model(&m); }
};
using LibsvmModel = std::unique_ptr<svm_model, ModelDeleter>;

// Trains with libsvm and saves with svm_save_model to `path`.
void trainAndSave(Rows& rows, int svmType, int kernel, const QString& path) {
    std::vector<svm_node*> x;
    std::vector<double> y;
    for (std::size_t i = 0; i < rows.sparse.size(); ++i) {
        x.push_back(rows.sparse[i].data());
        y.push_back(target(rows.dense[i]));
    }
    svm_problem problem{static_cast<int>(y.size()), y.data(), x.data()};
    svm_parameter param{};
    param.svm_type = svmType;
    param.kernel_type = kernel;
    param.degree = 3;
    param.gamma = kernel == SIGMOID ? 0.2 : 0.7;
    param.coef0 = kernel == SIGMOID ? -0.1 : 0.4;
    param.cache_size = 40;
    param.eps = 1e-3;
    param.C = kernel == SIGMOID ? 0.5 : 4.0;
    param.p = 0.05;
    param.nu = 0.4;
    param.shrinking = 1;
    QVERIFY(svm_check_parameter(&problem, &param) == nullptr);
    svm_set_print_string_function(&quiet);
    LibsvmModel trained(svm_train(&problem, &param));
    QVERIFY(trained->l > 10);
    QCOMPARE(svm_save_model(qPrintable(path), trained.get()), 0);
}

// libsvm's kernel for one pair of sparse vectors, written out plainly here: it gives the scale
// of a prediction, |rho| + sum_i |coef_i K(x, s_i)|.
double kernelValue(const svm_parameter& p, const svm_node* x, const svm_node* s) {
    std::array<double, 16> a{}, b{};
    for (; x->index != -1; ++x) {
        a[static_cast<std::size_t>(x->index)] = x->value;
    }
    for (; s->index != -1; ++s) {
        b[static_cast<std::size_t>(s->index)] = s->value;
    }
    double dot = 0.0, distance = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j) {
        dot += a[j] * b[j];
        distance += (a[j] - b[j]) * (a[j] - b[j]);
    }
    switch (p.kernel_type) {
    case LINEAR:
        return dot;
    case POLY:
        return std::pow(p.gamma * dot + p.coef0, p.degree);
    case RBF:
        return std::exp(-p.gamma * distance);
    default:
        return std::tanh(p.gamma * dot + p.coef0);
    }
}

double scaleOfPrediction(const svm_model* m, const svm_node* x) {
    double scale = std::abs(m->rho[0]);
    for (int i = 0; i < m->l; ++i) {
        scale += std::abs(m->sv_coef[0][i] * kernelValue(m->param, x, m->SV[i]));
    }
    return scale;
}

// The worst |ours - libsvm| over many inputs (including inputs beyond the training range),
// relative to the scale of each prediction (above), and relative to the prediction itself
// wherever it is not a near cancellation (|f| >= 1 % of its scale). A prediction is a sum of
// terms of both signs; where they nearly cancel, libsvm's own result carries rounding errors of
// order n * 1e-16 of the scale, so nothing summed in another order can match it to 1e-12 of a
// near-zero value.
struct Agreement {
    double ofScale = 0.0;
    double ofValue = 0.0;
};

Agreement agreement(const SvrModel& ours, const svm_model* reference, const Rows& inputs) {
    Agreement worst;
    for (std::size_t i = 0; i < inputs.sparse.size(); ++i) {
        const double expected = svm_predict(reference, inputs.sparse[i].data());
        const double actual = ours.predict(inputs.dense[i]);
        const double scale = scaleOfPrediction(reference, inputs.sparse[i].data());
        const double error = std::abs(actual - expected);
        worst.ofScale = std::max(worst.ofScale, error / scale);
        if (std::abs(expected) >= 0.01 * scale) {
            worst.ofValue = std::max(worst.ofValue, error / std::abs(expected));
        }
    }
    return worst;
}

void verifyAgreement(const SvrModel& ours, const svm_model* reference, const Rows& inputs,
                     const QString& what) {
    const Agreement worst = agreement(ours, reference, inputs);
    QVERIFY2(worst.ofScale <= 1e-12 && worst.ofValue <= 1e-12,
             qPrintable(QStringLiteral("%1: worst error %2 of the scale, %3 of the value")
                            .arg(what)
                            .arg(worst.ofScale)
                            .arg(worst.ofValue)));
}

} // namespace

class TestSvrModel : public QObject {
    Q_OBJECT
private slots:
    void predictsAsLibsvm_data() {
        QTest::addColumn<int>("svmType");
        QTest::addColumn<int>("kernel");
        QTest::addColumn<int>("width");
        QTest::addColumn<double>("zeroChance");
        const std::pair<const char*, int> kernels[] = {
            {"linear", LINEAR}, {"polynomial", POLY}, {"rbf", RBF}, {"sigmoid", SIGMOID}};
        for (const auto& [name, kernel] : kernels) {
            QTest::addRow("epsilon-svr %s, 2 features", name)
                << int(EPSILON_SVR) << kernel << 2 << 0.0;
            QTest::addRow("nu-svr %s, 2 features", name) << int(NU_SVR) << kernel << 2 << 0.0;
            QTest::addRow("epsilon-svr %s, 5 sparse features", name)
                << int(EPSILON_SVR) << kernel << 5 << 0.3;
        }
    }

    void predictsAsLibsvm() {
        QFETCH(int, svmType);
        QFETCH(int, kernel);
        QFETCH(int, width);
        QFETCH(double, zeroChance);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("model.svr"));
        std::mt19937 random(1234u + static_cast<unsigned>(kernel * 7 + svmType + width));
        Rows training = randomRows(300, width, 1.0, zeroChance, random);
        trainAndSave(training, svmType, kernel, path);

        const LibsvmModel reference(svm_load_model(qPrintable(path)));
        QVERIFY(reference);
        const SvrModel ours = loadSvrModel(path.toStdString());
        QCOMPARE(ours.supportVectorCount(), Eigen::Index(reference->l));

        const Rows inputs = randomRows(500, width, 1.5, zeroChance, random);
        verifyAgreement(ours, reference.get(), inputs, QStringLiteral("prediction"));
    }

    // Inputs with fewer or more features than the model: libsvm treats the missing ones as 0.
    void inputsOfOtherWidthsAsLibsvm() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("model.svr"));
        std::mt19937 random(99);
        for (const int kernel : {LINEAR, POLY, RBF, SIGMOID}) {
            Rows training = randomRows(200, 3, 1.0, 0.0, random);
            trainAndSave(training, EPSILON_SVR, kernel, path);
            const LibsvmModel reference(svm_load_model(qPrintable(path)));
            const SvrModel ours = loadSvrModel(path.toStdString());
            for (const int width : {0, 1, 2, 5}) {
                const Rows inputs = randomRows(100, width, 1.2, 0.0, random);
                verifyAgreement(ours, reference.get(), inputs,
                                QStringLiteral("kernel %1, width %2").arg(kernel).arg(width));
            }
        }
    }

    // Our writer: libsvm reads what it writes and predicts what our model predicts, and our
    // reader reads back exactly the model that was written.
    void writtenModelsReadBackExactlyAndLoadInLibsvm() {
        QTemporaryDir dir;
        const QString libsvmPath = dir.filePath(QStringLiteral("libsvm.svr"));
        const QString oursPath = dir.filePath(QStringLiteral("ours.svr"));
        std::mt19937 random(7);
        for (const int kernel : {LINEAR, POLY, RBF, SIGMOID}) {
            Rows training = randomRows(150, 4, 1.0, 0.2, random);
            trainAndSave(training, NU_SVR, kernel, libsvmPath);
            const SvrModel model = loadSvrModel(libsvmPath.toStdString());
            saveSvrModel(model, oursPath.toStdString());

            const SvrModel again = loadSvrModel(oursPath.toStdString());
            QVERIFY(again.svmType() == model.svmType());
            QVERIFY(again.kernel().type == model.kernel().type);
            QCOMPARE(again.kernel().gamma, model.kernel().gamma);
            QCOMPARE(again.rho(), model.rho());
            QVERIFY(again.supportVectors() == model.supportVectors());
            QVERIFY(again.coefficients() == model.coefficients());

            const LibsvmModel reference(svm_load_model(qPrintable(oursPath)));
            QVERIFY(reference);
            const Rows inputs = randomRows(200, 4, 1.2, 0.2, random);
            verifyAgreement(model, reference.get(), inputs, QStringLiteral("written model"));
        }
    }

    void aModelWithoutSupportVectorsPredictsMinusRho() {
        std::istringstream text("svm_type epsilon_svr\nkernel_type rbf\ngamma 0.5\nnr_class 2\n"
                                "total_sv 0\nrho -0.25\nSV\n");
        const SvrModel model = readSvrModel(text, "empty");
        const double x[] = {0.1, 0.2};
        QCOMPARE(model.predict(x), 0.25);
    }
};

QTEST_APPLESS_MAIN(TestSvrModel)
#include "tst_SvrModel.moc"
