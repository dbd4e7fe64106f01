// The trainer: an SVR taught by the PD teacher reproduces the teacher's analytic law; the
// cross-validation error of a grid point equals the one computed here directly with libsvm on
// the same contiguous folds; progress, cancellation, bad input; the saved files load back.
#include "control/Errors.h"
#include "control/SvrController.h"
#include "control/SvrFiles.h"
#include "control/SvrGridSearch.h"
#include "control/SvrTrainer.h"

#include <QCryptographicHash>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <libsvm/svm.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <thread>

using namespace zmp::control;

namespace {

// The teacher, unfiltered: c = kp e + kd Δe / dt (tst_PdController checks PdController gives
// exactly this).
constexpr double kKp = -2.0;     // rad/m
constexpr double kKd = -0.1;     // rad s/m
constexpr double kPeriod = 0.01; // s

double teacher(double e, double de) {
    return kKp * e + kKd * de / kPeriod;
}

// Rows spread over the region a walk visits: |e| <= 2 cm, |Δe| <= 0.5 mm a period.
ControlSamples teacherSamples(int rows, unsigned seed, double shrink = 1.0) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> e(-0.02 * shrink, 0.02 * shrink);
    std::uniform_real_distribution<double> de(-5e-4 * shrink, 5e-4 * shrink);
    ControlSamples s;
    s.features.resize(rows, 2);
    s.targets_rad.resize(rows);
    for (int i = 0; i < rows; ++i) {
        s.features(i, 0) = e(random);
        s.features(i, 1) = de(random);
        s.targets_rad(i) = teacher(s.features(i, 0), s.features(i, 1));
    }
    s.source = "generated";
    return s;
}

// The controller's worst gap to the teacher over fresh rows.
double worstGap(const TrainingResult& result, const ControlSamples& test) {
    SvrController controller(result.model, result.scaling, result.features);
    double worst = 0.0;
    for (Eigen::Index i = 0; i < test.features.rows(); ++i) {
        const double c = controller.correction({test.features(i, 0), test.features(i, 1), kPeriod});
        worst = std::max(worst, std::abs(c - test.targets_rad(i)));
    }
    return worst;
}

void quiet(const char*) {}

struct ModelDeleter {
    void operator()(svm_model* m) const { svm_free_and_destroy_model(&m); }
};

// The mean squared error of k-fold cross-validation over contiguous blocks of rows, computed
// with libsvm alone.
double libsvmFoldMse(const ControlSamples& s, const HyperParameters& p, int folds) {
    const int rows = static_cast<int>(s.features.rows());
    std::vector<std::array<svm_node, 3>> nodes(static_cast<std::size_t>(rows));
    for (int i = 0; i < rows; ++i) {
        nodes[static_cast<std::size_t>(i)] = {svm_node{1, s.features(i, 0)},
                                              svm_node{2, s.features(i, 1)}, svm_node{-1, 0.0}};
    }
    svm_parameter param{};
    param.svm_type = EPSILON_SVR;
    param.kernel_type = RBF;
    param.gamma = p.gamma;
    param.C = p.c;
    param.p = p.epsilon;
    param.eps = 1e-3 * std::sqrt((s.targets_rad.array() - s.targets_rad.mean()).square().sum() /
                                 (s.targets_rad.size() - 1));
    param.cache_size = 100;
    param.shrinking = 1;
    svm_set_print_string_function(&quiet);
    double squares = 0.0;
    for (int f = 0; f < folds; ++f) {
        const int begin = rows * f / folds, end = rows * (f + 1) / folds;
        std::vector<svm_node*> x;
        std::vector<double> y;
        for (int i = 0; i < rows; ++i) {
            if (i < begin || i >= end) {
                x.push_back(nodes[static_cast<std::size_t>(i)].data());
                y.push_back(s.targets_rad(i));
            }
        }
        svm_problem problem{static_cast<int>(y.size()), y.data(), x.data()};
        std::unique_ptr<svm_model, ModelDeleter> model(svm_train(&problem, &param));
        for (int i = begin; i < end; ++i) {
            const double r = svm_predict(model.get(), nodes[static_cast<std::size_t>(i)].data()) -
                             s.targets_rad(i);
            squares += r * r;
        }
    }
    return squares / rows;
}

TrainerOptions smallGrid(int folds, int workers = 0) {
    TrainerOptions options;
    options.grid = TrainingGrid{{1.0, 10.0}, {1e-3}, {0.5, 2.0}};
    options.folds = folds;
    options.workers = workers;
    return options;
}

} // namespace

class TestSvrTrainer : public QObject {
    Q_OBJECT
private slots:
    void rbfModelReproducesTheTeacher() {
        TrainerOptions options;
        options.parameters = {100.0, 2e-4, 0.5};
        const TrainingResult result = trainSvr(teacherSamples(400, 1), options);
        QVERIFY(result.scaling);
        QVERIFY(result.model.supportVectorCount() > 10);
        const double gap = worstGap(result, teacherSamples(300, 2, 0.95));
        // Teacher corrections reach 0.045 rad; the tube's half width is 2e-4 rad.
        QVERIFY2(gap <= 3e-4, qPrintable(QStringLiteral("worst gap %1 rad").arg(gap)));
        QVERIFY(result.trainingRmse_rad <= 2e-4);
        QVERIFY(result.grid.empty());
    }

    // A linear kernel learns a linear law to within its tube, and far outside the training
    // region (here 3 times as far) to within the tube scaled as far.
    void linearModelIsTheTeachersLaw() {
        TrainerOptions options;
        options.kernel.type = KernelType::Linear;
        options.parameters = {100.0, 1e-5, 0.0};
        const TrainingResult result = trainSvr(teacherSamples(200, 3), options);
        const double gap = worstGap(result, teacherSamples(200, 4, 3.0));
        QVERIFY2(gap <= 5e-5, qPrintable(QStringLiteral("worst gap %1 rad").arg(gap)));
    }

    void crossValidationIsLibsvmOnContiguousFolds_data() {
        QTest::addColumn<int>("workers");
        QTest::newRow("1 worker") << 1;
        QTest::newRow("2 workers") << 2;
        QTest::newRow("3 workers") << 3;
    }

    void crossValidationIsLibsvmOnContiguousFolds() {
        QFETCH(int, workers);
        ControlSamples s = teacherSamples(120, 5);
        s.features.col(0) /= 0.02; // features already of order 1: no scaling needed
        s.features.col(1) /= 5e-4;
        TrainerOptions options = smallGrid(4, workers);
        options.scaleFeatures = false;
        const TrainingResult result = trainSvr(s, options);
        QVERIFY(!result.scaling);
        QCOMPARE(result.grid.size(), std::size_t(4));
        QCOMPARE(result.folds, 4);
        double best = std::numeric_limits<double>::infinity();
        for (const GridPoint& point : result.grid) {
            const double expected = libsvmFoldMse(s, point.parameters, 4);
            QVERIFY2(std::abs(point.cvMse_rad2 - expected) <= 1e-12 * expected,
                     qPrintable(QStringLiteral("%1 vs %2").arg(point.cvMse_rad2).arg(expected)));
            best = std::min(best, expected);
        }
        for (const GridPoint& point : result.grid) {
            if (point.cvMse_rad2 == best) {
                QCOMPARE(result.chosen.c, point.parameters.c);
                QCOMPARE(result.chosen.gamma, point.parameters.gamma);
                break;
            }
        }
    }

    // The default grid (32 points, 5 folds): the same chosen point and the same errors, to the
    // bit, whatever the number of workers.
    void gridResultDoesNotDependOnTheWorkers() {
        const ControlSamples s = teacherSamples(150, 11);
        TrainerOptions options;
        options.grid = defaultGrid(s);
        options.workers = 1;
        const TrainingResult one = trainSvr(s, options);
        options.workers = 2;
        const TrainingResult two = trainSvr(s, options);
        QCOMPARE(one.grid.size(), std::size_t(32));
        QCOMPARE(two.grid.size(), one.grid.size());
        for (std::size_t i = 0; i < one.grid.size(); ++i) {
            QCOMPARE(two.grid[i].parameters.c, one.grid[i].parameters.c);
            QCOMPARE(two.grid[i].parameters.epsilon, one.grid[i].parameters.epsilon);
            QCOMPARE(two.grid[i].parameters.gamma, one.grid[i].parameters.gamma);
            QVERIFY(two.grid[i].cvMse_rad2 == one.grid[i].cvMse_rad2); // bit for bit
        }
        QCOMPARE(two.chosen.c, one.chosen.c);
        QCOMPARE(two.chosen.epsilon, one.chosen.epsilon);
        QCOMPARE(two.chosen.gamma, one.chosen.gamma);
        QVERIFY(two.trainingRmse_rad == one.trainingRmse_rad);
        QCOMPARE(trainingWorkers(0, 160), int(std::max(1U, std::thread::hardware_concurrency())));
        QCOMPARE(trainingWorkers(4, 3), 3);
    }

    // With several workers the points finish in any order, but every fit is counted once, the
    // count only grows, and each finished point carries the error the result gives it.
    void reportsProgressFromSeveralWorkers() {
        std::vector<TrainingProgress> reports;
        const TrainingResult result =
            trainSvr(teacherSamples(60, 6), smallGrid(3, 2),
                     [&](const TrainingProgress& p) { reports.push_back(p); });
        QCOMPARE(reports.size(), std::size_t(13 + 4));
        int done = 0;
        std::size_t finished = 0;
        for (const TrainingProgress& p : reports) {
            QCOMPARE(p.total, 13);
            if (p.finished) {
                ++finished;
                QCOMPARE(p.done, done);
                const auto same = [&](const GridPoint& g) {
                    return g.parameters.c == p.finished->parameters.c &&
                           g.parameters.gamma == p.finished->parameters.gamma &&
                           g.cvMse_rad2 == p.finished->cvMse_rad2;
                };
                QVERIFY(std::any_of(result.grid.begin(), result.grid.end(), same));
            } else {
                QCOMPARE(p.done, done + 1);
                done = p.done;
            }
        }
        QCOMPARE(done, 13);
        QCOMPARE(finished, std::size_t(4));
    }

    void reportsProgressForEveryTraining() {
        std::vector<TrainingProgress> reports;
        trainSvr(teacherSamples(60, 6), smallGrid(3, 1),
                 [&](const TrainingProgress& p) { reports.push_back(p); });
        // 4 grid points x 3 folds, then the final model; plus one report per finished point.
        QCOMPARE(reports.size(), std::size_t(13 + 4));
        int done = 0, finished = 0;
        for (const TrainingProgress& p : reports) {
            QCOMPARE(p.total, 13);
            if (p.finished) {
                ++finished;
                QCOMPARE(p.done, done);
                QCOMPARE(p.done % 3, 0);
            } else {
                QCOMPARE(p.done, done + 1);
                done = p.done;
            }
        }
        QCOMPARE(done, 13);
        QCOMPARE(finished, 4);
    }

    void cancellationStopsBeforeTheNextTraining_data() {
        QTest::addColumn<int>("workers");
        QTest::newRow("1 worker") << 1;
        QTest::newRow("2 workers") << 2;
    }

    // Nothing is reported once the flag is set (fits under way end, no other starts).
    void cancellationStopsBeforeTheNextTraining() {
        QFETCH(int, workers);
        std::atomic<bool> cancel{false};
        int reports = 0;
        QVERIFY_THROWS_EXCEPTION(TrainingCancelled,
                                 trainSvr(
                                     teacherSamples(60, 7), smallGrid(3, workers),
                                     [&](const TrainingProgress& p) {
                                         ++reports;
                                         if (p.done == 2) {
                                             cancel = true;
                                         }
                                     },
                                     &cancel));
        QCOMPARE(reports, 2);
    }

    void rejectsBadInput() {
        TrainerOptions options;
        QVERIFY_THROWS_EXCEPTION(InputError, trainSvr(ControlSamples{}, options));
        ControlSamples noTargets = teacherSamples(10, 8);
        noTargets.targets_rad.resize(0);
        QVERIFY_THROWS_EXCEPTION(InputError, trainSvr(noTargets, options));
        options.parameters.c = 0.0;
        QVERIFY_THROWS_EXCEPTION(InputError, trainSvr(teacherSamples(10, 8), options));
        options.parameters = {1.0, -0.1, 0.5};
        QVERIFY_THROWS_EXCEPTION(InputError, trainSvr(teacherSamples(10, 8), options));
        options.parameters = {1.0, 0.1, 0.0};
        QVERIFY_THROWS_EXCEPTION(InputError, trainSvr(teacherSamples(10, 8), options));
        QVERIFY_THROWS_EXCEPTION(InputError, trainSvr(teacherSamples(9, 8), smallGrid(5)));
        QVERIFY_THROWS_EXCEPTION(InputError, trainSvr(teacherSamples(30, 8), smallGrid(1)));
        try {
            trainSvr(teacherSamples(9, 8), smallGrid(5));
        } catch (const InputError& e) {
            QCOMPARE(QString::fromUtf8(e.what()),
                     QStringLiteral("train: 9 rows are too few for 5 folds (2 rows a fold)"));
        }
    }

    void defaultGridFollowsTheTargetsSpread() {
        ControlSamples s = teacherSamples(3, 9);
        s.targets_rad << 2.0, 4.0, 6.0; // standard deviation 2
        const TrainingGrid g = defaultGrid(s);
        QCOMPARE(g.c, (std::vector<double>{0.2, 2.0, 20.0, 200.0}));
        QCOMPARE(g.gamma, (std::vector<double>{0.1, 0.5, 2.0, 8.0}));
        QCOMPARE(g.epsilon, (std::vector<double>{0.02, 0.2}));
    }

    // An epsilon-SVR on y with (C, epsilon) is the one on k y with (k C, k epsilon), its
    // solution scaled by k (substitute w = k w', xi = k xi' in the primal). With k a power of two
    // every product libsvm forms scales exactly, so the grid of the same factors chooses the same
    // point and its errors and predictions scale by k^2 and k to rounding.
    void aGridFactorMeansTheSameWhateverTheTargetsScale() {
        const ControlSamples s = teacherSamples(200, 12);
        ControlSamples scaled = s;
        constexpr double k = 1.0 / 256.0;
        scaled.targets_rad *= k;
        const GridSettings settings{{1.0, 100.0}, {0.05}, {0.5, 2.0}};
        TrainerOptions options;
        options.folds = 4;
        options.workers = 1;
        options.grid = gridFor(s, settings);
        const TrainingResult one = trainSvr(s, options);
        options.grid = gridFor(scaled, settings);
        const TrainingResult other = trainSvr(scaled, options);
        QCOMPARE(other.chosen.c, k * one.chosen.c);
        QCOMPARE(other.chosen.epsilon, k * one.chosen.epsilon);
        QCOMPARE(other.chosen.gamma, one.chosen.gamma);
        QCOMPARE(other.grid.size(), one.grid.size());
        for (std::size_t i = 0; i < one.grid.size(); ++i) {
            QVERIFY(std::abs(other.grid[i].cvMse_rad2 - k * k * one.grid[i].cvMse_rad2) <=
                    1e-9 * k * k * one.grid[i].cvMse_rad2);
        }
        SvrController a(one.model, one.scaling, one.features);
        SvrController b(other.model, other.scaling, other.features);
        const ControlSamples test = teacherSamples(50, 13);
        for (Eigen::Index i = 0; i < test.features.rows(); ++i) {
            const ControlInput in{test.features(i, 0), test.features(i, 1), kPeriod};
            const double expected = k * a.correction(in);
            QVERIFY(std::abs(b.correction(in) - expected) <= 1e-9 * std::abs(expected) + 1e-15);
        }
    }

    void savedFilesLoadBackAndNameTheirData() {
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("teach.csv"));
        {
            const ControlSamples s = teacherSamples(80, 10);
            QFile f(csv);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("e_m,de_m,correction_rad\n");
            for (Eigen::Index i = 0; i < s.features.rows(); ++i) {
                f.write(QStringLiteral("%1,%2,%3\n")
                            .arg(s.features(i, 0), 0, 'g', 17)
                            .arg(s.features(i, 1), 0, 'g', 17)
                            .arg(s.targets_rad(i), 0, 'g', 17)
                            .toUtf8());
            }
        }
        const ControlSamples samples = loadControlSamples(csv.toStdString(), CsvTargets::Required);
        const TrainerOptions options = smallGrid(2);
        const TrainingResult result = trainSvr(samples, options);
        const std::filesystem::path model = dir.filePath(QStringLiteral("pd.svr")).toStdString();
        saveTraining(result, samples, options, model);

        const LoadedSvr loaded = loadSvr(model);
        QVERIFY(loaded.scaling && loaded.sidecar);
        QCOMPARE(loaded.scalePath, scalePathFor(model));
        const Sidecar& meta = *loaded.sidecar;
        QCOMPARE(meta.get("training.rows"), std::optional<std::string>("80"));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray hash = QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
        QCOMPARE(meta.get("training.sha256"),
                 std::optional<std::string>(hash.toHex().toStdString()));
        QCOMPARE(meta.get("kernel"), std::optional<std::string>("rbf"));
        QCOMPARE(meta.get("selection"), std::optional<std::string>("cross-validation"));
        QCOMPARE(meta.get("cv.folds"), std::optional<std::string>("2"));
        QCOMPARE(meta.get("scale"), std::optional<std::string>("pd.svr.scale"));
        QVERIFY(meta.get("cv.mse_rad2"));

        SvrController inMemory(result.model, result.scaling, result.features);
        SvrController fromFiles(loaded.model, loaded.scaling, loaded.features);
        for (Eigen::Index i = 0; i < samples.features.rows(); ++i) {
            const ControlInput in{samples.features(i, 0), samples.features(i, 1), kPeriod};
            QCOMPARE(fromFiles.correction(in), inMemory.correction(in));
        }

        // Without its sidecar the model loads unscaled; a scaling can be named instead.
        QVERIFY(std::filesystem::remove(sidecarPathFor(model)));
        QVERIFY(!loadSvr(model).scaling);
        QVERIFY(loadSvr(model, scalePathFor(model)).scaling);
        // A sidecar naming a scaling that is not there is a file error.
        {
            QFile side(QString::fromStdString(sidecarPathFor(model).string()));
            QVERIFY(side.open(QIODevice::WriteOnly));
            side.write("format=zmp-svr-sidecar 1\nscale=gone.scale\n");
        }
        QVERIFY_THROWS_EXCEPTION(FileError, loadSvr(model));
    }

    // A model of the CoM's error (trained on the com teacher's rows, docs/controller.md) says so
    // in its sidecar, loads back as such, and reads the CoM's error and its change, not e and
    // Δe: the oracle is the same model read as one of the paper's features, fed the CoM's values.
    void aModelOfTheCoMErrorReadsTheCoMError() {
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("com.csv"));
        {
            const ControlSamples s = teacherSamples(60, 11);
            QFile f(csv);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("com_de_m,correction_rad,com_e_m\n"); // any column order
            for (Eigen::Index i = 0; i < s.features.rows(); ++i) {
                f.write(QStringLiteral("%1,%2,%3\n")
                            .arg(s.features(i, 1), 0, 'g', 17)
                            .arg(s.targets_rad(i), 0, 'g', 17)
                            .arg(s.features(i, 0), 0, 'g', 17)
                            .toUtf8());
            }
        }
        const ControlSamples samples = loadControlSamples(csv.toStdString(), CsvTargets::Required);
        QVERIFY(samples.kind == SvrFeatures::ComError);
        QVERIFY(controlSamplesCsv(samples).starts_with("com_e_m,com_de_m,correction_rad\n"));
        TrainerOptions options;
        options.parameters = {10.0, 0.1 * targetSpread(samples), 1.0};
        const TrainingResult result = trainSvr(samples, options);
        QVERIFY(result.features == SvrFeatures::ComError);
        const std::filesystem::path model = dir.filePath(QStringLiteral("com.svr")).toStdString();
        saveTraining(result, samples, options, model);

        const LoadedSvr loaded = loadSvr(model);
        QVERIFY(loaded.features == SvrFeatures::ComError);
        QCOMPARE(loaded.sidecar->get("feature.1"), std::optional<std::string>("com_e_m"));
        QCOMPARE(loaded.sidecar->get("feature.2"), std::optional<std::string>("com_de_m"));
        SvrController com(loaded.model, loaded.scaling, loaded.features);
        SvrController asZmp(loaded.model, loaded.scaling, SvrFeatures::ZmpError);
        for (Eigen::Index i = 0; i < samples.features.rows(); ++i) {
            const double a = samples.features(i, 0);
            const double b = samples.features(i, 1);
            // The ZMP's error given nonsense: a model of the CoM must not read it.
            const ControlInput in{0.5, -0.5, kPeriod, a, b};
            QCOMPARE(com.correction(in), asZmp.correction({a, b, kPeriod}));
            QCOMPARE(com.correctionOf({a, b}), com.correction(in));
        }

        // A CSV with both pairs is refused (which would be meant?), and so is a sidecar that
        // names features this controller cannot give.
        std::istringstream both("e_m,de_m,com_e_m,com_de_m,correction_rad\n0,0,0,0,0\n");
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 readControlSamples(both, "both.csv", CsvTargets::Required));
        {
            QFile side(QString::fromStdString(sidecarPathFor(model).string()));
            QVERIFY(side.open(QIODevice::WriteOnly));
            side.write("format=zmp-svr-sidecar 1\nscale=com.svr.scale\nfeature.1=x_m\n"
                       "feature.2=dx_m\n");
        }
        try {
            loadSvr(model);
            QFAIL("a sidecar naming unknown features was read");
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find("x_m") != std::string::npos, e.what());
        }
    }
};

QTEST_APPLESS_MAIN(TestSvrTrainer)
#include "tst_SvrTrainer.moc"
