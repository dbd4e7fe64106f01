#include "widgets/SvrTrainingDialog.h"
#include "widgets/FileChooser.h"

#include "control/Errors.h"
#include "control/SvrFiles.h"
#include "widgets/SvrTrainingCharts.h"

#include <QCloseEvent>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace zmp::widgets {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

QString joined(const std::vector<double>& values) {
    QStringList parts;
    for (const double v : values) {
        parts << QLocale::c().toString(v, 'g', 15);
    }
    return parts.join(QStringLiteral(", "));
}

// "0.1, 1, 10" (C locale: the comma separates the values); none when a value does not parse,
// is not finite or is not above `minimum` (or at least 0 where zero is allowed).
std::optional<std::vector<double>> parsedList(const QString& text, bool zeroAllowed) {
    std::vector<double> values;
    for (const QString& part : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double v = QLocale::c().toDouble(part.trimmed(), &ok);
        if (!ok || !std::isfinite(v) || v < 0 || (v == 0 && !zeroAllowed)) {
            return std::nullopt;
        }
        values.push_back(v);
    }
    if (values.empty()) {
        return std::nullopt;
    }
    return values;
}

QLineEdit* listField(const std::vector<double>& values, const char* name, QWidget* parent) {
    auto* field = new QLineEdit(joined(values), parent);
    field->setObjectName(QString::fromLatin1(name));
    return field;
}

} // namespace

SvrTrainingDialog::SvrTrainingDialog(std::function<QStringList()> selected, QWidget* parent)
    : QDialog(parent)
    , selected_(std::move(selected))
    , folder_(QDir::homePath()) {
    setObjectName("svrTrainingDialog");
    setWindowTitle(tr("Train SVR"));
    auto* layout = new QVBoxLayout(this);

    auto* top = new QHBoxLayout;
    auto* sessionBox = new QGroupBox(tr("Sessions (walks under a teacher: pd or com)"), this);
    auto* sessionLayout = new QVBoxLayout(sessionBox);
    sessions_ = new QListWidget(sessionBox);
    sessions_->setObjectName("svrSessions");
    sessions_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    sessionLayout->addWidget(sessions_);
    auto* sessionButtons = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add files…"), sessionBox);
    connect(add, &QPushButton::clicked, this, &SvrTrainingDialog::addFiles);
    sessionButtons->addWidget(add);
    if (selected_) {
        auto* fromBrowser = new QPushButton(tr("Browser's selection"), sessionBox);
        fromBrowser->setObjectName("svrFromBrowser");
        connect(fromBrowser, &QPushButton::clicked, this,
                [this] { setSessions(sessions() + selected_()); });
        sessionButtons->addWidget(fromBrowser);
    }
    auto* remove = new QPushButton(tr("Remove"), sessionBox);
    connect(remove, &QPushButton::clicked, this, [this] {
        qDeleteAll(sessions_->selectedItems());
        updateButtons();
    });
    sessionButtons->addWidget(remove);
    sessionLayout->addLayout(sessionButtons);
    top->addWidget(sessionBox, 3);

    auto* gridBox = new QGroupBox(tr("Grid"), this);
    auto* form = new QFormLayout(gridBox);
    const control::GridSettings defaults;
    c_ = listField(defaults.cFactor, "svrGridC", gridBox);
    c_->setToolTip(tr("Factors of the teacher's corrections' standard deviation."));
    epsilon_ = listField(defaults.epsilonFactor, "svrGridEpsilon", gridBox);
    epsilon_->setToolTip(tr("Factors of the teacher's corrections' standard deviation."));
    gamma_ = listField(defaults.gamma, "svrGridGamma", gridBox);
    folds_ = new QSpinBox(gridBox);
    folds_->setObjectName("svrFolds");
    folds_->setRange(2, 20);
    folds_->setValue(control::TrainerOptions{}.folds);
    workers_ = new QSpinBox(gridBox);
    workers_->setObjectName("svrWorkers");
    workers_->setRange(1, 64);
    workers_->setValue(std::max(1, QThread::idealThreadCount()));
    form->addRow(tr("C × std"), c_);
    form->addRow(tr("ε × std"), epsilon_);
    form->addRow(tr("γ"), gamma_);
    form->addRow(tr("Folds"), folds_);
    form->addRow(tr("Workers"), workers_);
    top->addWidget(gridBox, 2);
    layout->addLayout(top);

    auto* progressRow = new QHBoxLayout;
    progress_ = new QProgressBar(this);
    progress_->setObjectName("svrProgress");
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progressRow->addWidget(progress_, 1);
    train_ = new QPushButton(tr("&Train"), this);
    train_->setObjectName("svrTrain");
    cancel_ = new QPushButton(tr("&Cancel training"), this);
    cancel_->setObjectName("svrCancel");
    progressRow->addWidget(train_);
    progressRow->addWidget(cancel_);
    layout->addLayout(progressRow);
    status_ =
        new QLabel(tr("Add sessions recorded with the pd or com controller, then Train."), this);
    status_->setObjectName("svrStatus");
    status_->setWordWrap(true);
    layout->addWidget(status_);

    charts_ = new SvrTrainingCharts(this);
    layout->addWidget(charts_, 1);
    result_ = new QLabel(this);
    result_->setObjectName("svrResult");
    result_->setWordWrap(true);
    result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(result_);

    auto* bottom = new QHBoxLayout;
    bottom->addStretch(1);
    save_ = new QPushButton(tr("&Save…"), this);
    save_->setObjectName("svrSave");
    load_ = new QPushButton(tr("&Load into controller"), this);
    load_->setObjectName("svrLoad");
    load_->setToolTip(tr("The saved model becomes the pending SVR model; Apply sends it."));
    auto* close = new QPushButton(tr("Close"), this);
    bottom->addWidget(save_);
    bottom->addWidget(load_);
    bottom->addWidget(close);
    layout->addLayout(bottom);

    connect(train_, &QPushButton::clicked, this, &SvrTrainingDialog::train);
    connect(cancel_, &QPushButton::clicked, this, &SvrTrainingDialog::cancel);
    connect(save_, &QPushButton::clicked, this, &SvrTrainingDialog::chooseSaveFile);
    connect(load_, &QPushButton::clicked, this, &SvrTrainingDialog::loadIntoController);
    connect(close, &QPushButton::clicked, this, &QDialog::close);
    connect(&run_, &SvrTrainingRun::rowsRead, this, [this](int rows, int files) {
        setStatus(tr("Training on %1 rows from %2 session(s)…").arg(rows).arg(files));
    });
    connect(&run_, &SvrTrainingRun::progress, this, [this](int done, int total) {
        progress_->setRange(0, total);
        progress_->setValue(done);
    });
    connect(&run_, &SvrTrainingRun::pointFinished, charts_, &SvrTrainingCharts::setPointError);
    connect(&run_, &SvrTrainingRun::finished, this, &SvrTrainingDialog::onFinished);
    connect(&run_, &SvrTrainingRun::failed, this, [this](const QString& why) {
        setStatus(tr("Refused: %1").arg(why));
        updateButtons();
    });
    connect(&run_, &SvrTrainingRun::cancelled, this, [this] {
        setStatus(tr("Training cancelled; nothing was kept. (A libsvm fit under way cannot be "
                     "interrupted: it ends in the background and is discarded.)"));
        progress_->setValue(0);
        updateButtons();
    });
    resize(1000, 640);
    updateButtons();
}

QStringList SvrTrainingDialog::sessions() const {
    QStringList paths;
    for (int i = 0; i < sessions_->count(); ++i) {
        paths << sessions_->item(i)->data(Qt::UserRole).toString();
    }
    return paths;
}

void SvrTrainingDialog::setSessions(const QStringList& paths) {
    sessions_->clear();
    QStringList seen;
    for (const QString& path : paths) {
        if (seen.contains(path)) {
            continue;
        }
        seen << path;
        auto* item = new QListWidgetItem(QFileInfo(path).fileName(), sessions_);
        item->setData(Qt::UserRole, path);
        item->setToolTip(path);
    }
    updateButtons();
}

QString SvrTrainingDialog::status() const {
    return status_->text();
}

bool SvrTrainingDialog::train() {
    if (run_.running()) {
        return false;
    }
    if (sessions_->count() == 0) {
        setStatus(tr("Refused: no sessions to train on."));
        return false;
    }
    const auto c = parsedList(c_->text(), false);
    const auto epsilon = parsedList(epsilon_->text(), true);
    const auto gamma = parsedList(gamma_->text(), false);
    if (!c || !epsilon || !gamma) {
        setStatus(tr("Refused: the grid's %1 is not a list of numbers %2 "
                     "(comma between them, '.' for decimals).")
                      .arg(!c         ? tr("C")
                           : !epsilon ? tr("ε")
                                      : tr("γ"),
                           !epsilon && c ? tr("of 0 or more") : tr("above 0")));
        return false;
    }
    const std::size_t points = c->size() * epsilon->size() * gamma->size();
    if (points > kMaxGridPoints) {
        setStatus(tr("Refused: the grid has %1 points (C × ε × γ); at most %2 are trained.")
                      .arg(points)
                      .arg(kMaxGridPoints));
        return false;
    }
    control::TrainerOptions options;
    options.folds = folds_->value();
    options.workers = workers_->value();
    const control::GridSettings grid{*c, *epsilon, *gamma};
    charts_->startGrid(static_cast<int>(points));
    result_->clear();
    progress_->setRange(0, 0); // busy until the rows are read
    run_.start(sessions(), grid, options);
    setStatus(tr("Reading the sessions…"));
    updateButtons();
    return true;
}

void SvrTrainingDialog::cancel() {
    run_.cancel(); // says cancelled() at once, when one runs
}

void SvrTrainingDialog::onFinished() {
    const control::TrainingResult& r = *run_.result();
    charts_->showResult(r, run_.samples());
    double cvMse = std::nan("");
    for (const control::GridPoint& p : r.grid) {
        if (p.parameters.c == r.chosen.c && p.parameters.epsilon == r.chosen.epsilon &&
            p.parameters.gamma == r.chosen.gamma) {
            cvMse = p.cvMse_rad2;
        }
    }
    result_->setText(tr("Chosen: C %1, ε %2°, γ %3 — CV RMS error %4° (%5 folds); the fit's RMS "
                        "error on all %6 rows %7°; %8 support vectors.")
                         .arg(r.chosen.c, 0, 'g', 4)
                         .arg(r.chosen.epsilon * kDegrees, 0, 'g', 3)
                         .arg(r.chosen.gamma, 0, 'g', 4)
                         .arg(std::sqrt(cvMse) * kDegrees, 0, 'g', 3)
                         .arg(r.folds)
                         .arg(run_.samples().features.rows())
                         .arg(r.trainingRmse_rad * kDegrees, 0, 'g', 3)
                         .arg(r.model.supportVectorCount()));
    saved_.clear();
    setStatus(tr("Trained. Save it to keep it; nothing is loaded by itself."));
    updateButtons();
}

void SvrTrainingDialog::addFiles() {
    FileChoice choice{tr("Sessions to train on"), folder_, tr("Sessions (*.db);;All files (*)")};
    choice.mode = QFileDialog::ExistingFiles;
    chooseFiles(this, choice, [this](const QStringList& files) {
        folder_ = QFileInfo(files.first()).absolutePath();
        setSessions(sessions() + files);
    });
}

void SvrTrainingDialog::chooseSaveFile() {
    FileChoice choice{tr("Save the SVR model"), folder_, tr("SVR models (*.svr);;All files (*)")};
    choice.accept = QFileDialog::AcceptSave;
    choice.mode = QFileDialog::AnyFile;
    chooseFile(this, choice, [this](const QString& path) {
        folder_ = QFileInfo(path).absolutePath();
        saveTo(path);
    });
}

bool SvrTrainingDialog::saveTo(const QString& path) {
    if (!run_.result() || run_.running()) {
        setStatus(tr("Refused: nothing trained to save."));
        return false;
    }
    try {
        control::saveTraining(*run_.result(), run_.samples(), run_.options(),
                              QFile::encodeName(path).toStdString());
    } catch (const std::exception& e) { // InputError (over a session), FileError
        setStatus(tr("Refused: save: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    saved_ = path;
    setStatus(tr("Saved %1 (+ .scale, .meta). Load into controller makes it the pending model.")
                  .arg(path));
    updateButtons();
    return true;
}

void SvrTrainingDialog::loadIntoController() {
    if (!saved_.isEmpty()) {
        setStatus(tr("%1 is the pending SVR model: Apply sends it to the loop.").arg(saved_));
        emit loadRequested(saved_); // a refusal replaces the line above
    }
}

void SvrTrainingDialog::closeEvent(QCloseEvent* event) {
    run_.cancel(); // a training does not outlive its window's use
    QDialog::closeEvent(event);
}

void SvrTrainingDialog::setStatus(const QString& text) {
    status_->setText(text);
}

void SvrTrainingDialog::updateButtons() {
    const bool running = run_.running();
    train_->setEnabled(!running && sessions_->count() > 0);
    cancel_->setEnabled(running);
    save_->setEnabled(!running && run_.result().has_value());
    load_->setEnabled(!running && !saved_.isEmpty());
}

} // namespace zmp::widgets
