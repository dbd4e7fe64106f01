#include "widgets/ExperimentDialog.h"

#include "experiment/ExperimentError.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace zmp::widgets {

namespace {

QSpinBox* integer(QWidget* parent, const QString& name, int min, int max, int value) {
    auto* box = new QSpinBox(parent);
    box->setObjectName(name);
    box->setRange(min, max);
    box->setValue(value);
    return box;
}

QString gridText(const QDoubleSpinBox* from, const QDoubleSpinBox* to, const QSpinBox* n) {
    return QString("%1:%2:%3").arg(from->value()).arg(to->value()).arg(n->value());
}

} // namespace

QDoubleSpinBox* ExperimentDialog::number(const QString& name, double min, double max, double value,
                                         int decimals) {
    auto* box = new QDoubleSpinBox(this);
    box->setObjectName(name);
    box->setDecimals(decimals);
    box->setRange(min, max);
    box->setSingleStep(std::pow(10.0, 1 - decimals));
    box->setValue(value);
    return box;
}

ExperimentDialog::ExperimentDialog(Kind kind, const QString& folder, QWidget* parent)
    : QDialog(parent)
    , kind_(kind)
    , seeds_(integer(this, "experimentSeeds", 1, 1000, 1))
    , steps_(integer(this, "experimentSteps", 1, 100, 4))
    , folder_(new QLineEdit(folder, this))
    , problem_(new QLabel(this)) {
    setObjectName("experimentDialog");
    setWindowTitle(kind == Kind::Table1   ? tr("Table 1: α_e and H_e")
                   : kind == Kind::Table2 ? tr("Table 2: XN_RMS and NM_RMS by reference")
                                          : tr("Sweep: α and H over a grid"));
    folder_->setObjectName("experimentFolder");
    folder_->setToolTip(tr("Every walk is recorded here as a session (made if missing; a "
                           "session that exists already is never written over)"));
    problem_->setObjectName("experimentProblem");
    problem_->setStyleSheet(QStringLiteral("color: #b00020"));
    problem_->setWordWrap(true);
    auto* form = new QFormLayout;
    if (kind == Kind::Sweep) {
        const auto row = [this](QDoubleSpinBox* a, QDoubleSpinBox* b, QSpinBox* n) {
            auto* line = new QHBoxLayout;
            line->addWidget(a);
            line->addWidget(new QLabel(tr("to"), this));
            line->addWidget(b);
            line->addWidget(new QLabel(tr("values"), this));
            line->addWidget(n);
            return line;
        };
        const experiment::SweepSpec d;
        alphaFrom_ = number("sweepAlphaFrom", -1, 1, d.alpha.from, 3);
        alphaTo_ = number("sweepAlphaTo", -1, 1, d.alpha.to, 3);
        alphaCount_ = integer(this, "sweepAlphaCount", 1, 50, d.alpha.count);
        hFrom_ = number("sweepHFrom", 0, 1, d.h.from, 3);
        hTo_ = number("sweepHTo", 0, 1, d.h.to, 3);
        hCount_ = integer(this, "sweepHCount", 1, 50, d.h.count);
        stepLength_ = number("sweepStepLength", 0.001, 0.15, d.stepLength_m, 3);
        stepLength_->setSuffix(QStringLiteral(" m"));
        swingTime_ = number("sweepSwingTime", 0.5, 10, d.swingTime_s, 2);
        swingTime_->setSuffix(QStringLiteral(" s"));
        form->addRow(tr("α (fraction of B):"), row(alphaFrom_, alphaTo_, alphaCount_));
        form->addRow(tr("H (constant):"), row(hFrom_, hTo_, hCount_));
        form->addRow(tr("Step length B:"), stepLength_);
        form->addRow(tr("Swing time T_s:"), swingTime_);
    }
    if (kind != Kind::Table2) {
        controller_ = new QComboBox(this);
        controller_->setObjectName("experimentController");
        controller_->addItems({"svr", "pd", "none"});
        form->addRow(tr("Controller:"), controller_);
    }
    form->addRow(tr("Seeds (1..N):"), seeds_);
    form->addRow(tr("Steps a walk:"), steps_);
    form->addRow(tr("Sessions folder:"), folder_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("&Run"));
    connect(buttons, &QDialogButtonBox::accepted, this, &ExperimentDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(problem_);
    layout->addWidget(buttons);
}

int ExperimentDialog::seeds() const {
    return seeds_->value();
}

int ExperimentDialog::steps() const {
    return steps_->value();
}

QString ExperimentDialog::folder() const {
    return folder_->text().trimmed();
}

std::string ExperimentDialog::controller() const {
    return controller_ ? controller_->currentText().toStdString() : std::string("svr");
}

experiment::Table1Spec ExperimentDialog::table1() const {
    experiment::Table1Spec spec;
    spec.controller = controller();
    return spec;
}

experiment::Table2Spec ExperimentDialog::table2() const {
    return {};
}

experiment::SweepSpec ExperimentDialog::sweep() const {
    experiment::SweepSpec spec;
    spec.alpha = experiment::parseGridAxis(gridText(alphaFrom_, alphaTo_, alphaCount_),
                                           QStringLiteral("α"), -1, 1);
    spec.h = experiment::parseGridAxis(gridText(hFrom_, hTo_, hCount_), QStringLiteral("H"), 0, 1);
    spec.stepLength_m = stepLength_->value();
    spec.swingTime_s = swingTime_->value();
    spec.controller = controller();
    return spec;
}

void ExperimentDialog::accept() {
    // What the operator typed is kept as typed: a refused grid is said, never corrected.
    if (folder().isEmpty()) {
        problem_->setText(tr("The sessions folder is needed: the walks are recorded there."));
        return;
    }
    if (kind_ == Kind::Sweep) {
        try {
            (void)sweep();
        } catch (const experiment::ExperimentUsageError& e) {
            problem_->setText(QString::fromUtf8(e.what()));
            return;
        }
    }
    problem_->clear();
    QDialog::accept();
}

} // namespace zmp::widgets
