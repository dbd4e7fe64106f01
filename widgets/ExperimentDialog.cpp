#include "ExperimentDialog.h"

#include "experiment/ExperimentError.h"
#include "experiment/ExperimentLimits.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace zmp::widgets {

namespace {

using namespace experiment;

QString range(const NumberLimit& l, const QString& unit = {}) {
    return QObject::tr("--%1, %2 to %3%4 (default %5)")
        .arg(QString::fromLatin1(l.option))
        .arg(l.min)
        .arg(l.max)
        .arg(unit)
        .arg(l.fallback);
}

QString title(ExperimentDialog::Kind kind) {
    switch (kind) {
    case ExperimentDialog::Kind::Table1:
        return QObject::tr("Table 1: α_e and H_e (eqs. 9-10), the H law (eq. 11)");
    case ExperimentDialog::Kind::Table2:
        return QObject::tr("Table 2: XN_RMS and NM_RMS (eqs. 12-13) by reference");
    case ExperimentDialog::Kind::Sweep:
        return QObject::tr("Sweep: α and a constant H over a grid");
    case ExperimentDialog::Kind::Figures:
        break;
    }
    return QObject::tr("Figures: Figs. 3, 6 and 10-12");
}

} // namespace

QString ExperimentDialog::nameOf(Kind kind) {
    switch (kind) {
    case Kind::Table1:
        return QStringLiteral("table1");
    case Kind::Table2:
        return QStringLiteral("table2");
    case Kind::Sweep:
        return QStringLiteral("sweep");
    case Kind::Figures:
        break;
    }
    return QStringLiteral("figures");
}

ExperimentDialog::ExperimentDialog(Kind kind, const QString& folder, QWidget* parent)
    : QDialog(parent)
    , kind_(kind) {
    setObjectName(QStringLiteral("experimentDialog"));
    setWindowTitle(title(kind));
    setModal(false);      // the live window's emergency stop stays within reach
    setMinimumWidth(560); // the note in a few lines, the folder's path readable
    auto* layout = new QVBoxLayout(this);
    auto* twin = new QLabel(
        tr("<b>The walks run on the twin</b> (the built-in simulated robot, lock-step, the "
           "paper's robot), <b>never on the connected robot</b>, whatever the console is "
           "connected to. The designed gait; the SVR is the default model. The same "
           "experiment as <tt>zmpctl experiment %1</tt> with these options.")
            .arg(nameOf(kind)),
        this);
    twin->setObjectName(QStringLiteral("twinNote"));
    twin->setWordWrap(true);
    layout->addWidget(twin);
    form_ = new QFormLayout;
    layout->addLayout(form_);

    addField("seeds", tr("Seeds 1..N"), QString::number(kSeedsLimit.fallback),
             range(kSeedsLimit) + tr(": walks per configuration, the simulator's seeds 1..N"));
    addField("steps", tr("Steps a walk"), QString::number(kStepsLimit.fallback),
             range(kStepsLimit));
    addField("workers", tr("Walks at once"), QString::number(workersDefault()),
             tr("--workers, %1 to %2 (default the cores); the results do not depend on it")
                 .arg(kWorkersLimit.min)
                 .arg(kWorkersLimit.max));
    switch (kind) {
    case Kind::Table1: {
        QStringList times;
        for (double t : Table1Spec{}.swingTimes) {
            times << QString::number(t);
        }
        addField("swing-times", tr("Swing times T_s (s)"), times.join(','),
                 tr("--swing-times, comma-separated, each %1 to %2 s")
                     .arg(kSwingTimeLimit.min)
                     .arg(kSwingTimeLimit.max));
        addField("step-length", tr("Step length B (m)"), QString::number(kStepLengthLimit.fallback),
                 range(kStepLengthLimit, " m"));
        addChoice("controller", tr("Controller"), kControllerNames);
        addChoice("reference", tr("Reference tracked"), kTable1ReferenceNames);
        break;
    }
    case Kind::Table2: {
        auto* row = new QHBoxLayout;
        for (const QString& c : Table2Spec{}.controllers) {
            auto* box = new QCheckBox(c, this);
            box->setObjectName(QStringLiteral("controller_") + c);
            box->setChecked(true);
            controllers_[c] = box;
            row->addWidget(box);
        }
        form_->addRow(tr("Controllers"), row);
        break;
    }
    case Kind::Sweep: {
        const SweepSpec spec;
        addField("alpha", tr("α grid FROM:TO:N"), spec.alpha.text(),
                 tr("--alpha, each %1 to %2, N 1 to 50")
                     .arg(kAlphaGridLimit.min)
                     .arg(kAlphaGridLimit.max));
        addField("h", tr("H grid FROM:TO:N"), spec.h.text(),
                 tr("--h, each %1 to %2, N 1 to 50").arg(kHGridLimit.min).arg(kHGridLimit.max));
        addField("step-length", tr("Step length B (m)"), QString::number(kStepLengthLimit.fallback),
                 range(kStepLengthLimit, " m"));
        addField("swing-time", tr("Swing time T_s (s)"), QString::number(kSwingTimeLimit.fallback),
                 range(kSwingTimeLimit, " s"));
        addChoice("controller", tr("Controller"), kControllerNames);
        break;
    }
    case Kind::Figures:
        break;
    }
    addField("output", tr("Sessions' folder"), folder,
             tr("--output: every walk is recorded here as a session (made if missing; an "
                "existing session is never written over); it opens in the Sessions dock"));

    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("experimentMessage"));
    message_->setWordWrap(true);
    layout->addWidget(message_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    run_ = buttons->addButton(tr("&Run on the twin"), QDialogButtonBox::AcceptRole);
    run_->setObjectName(QStringLiteral("runExperimentButton"));
    connect(run_, &QPushButton::clicked, this, &ExperimentDialog::take);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

QLineEdit* ExperimentDialog::addField(const QString& option, const QString& label,
                                      const QString& text, const QString& tip) {
    auto* edit = new QLineEdit(text, this);
    edit->setObjectName(QStringLiteral("field_") + option);
    edit->setToolTip(tip);
    fields_[option] = edit;
    form_->addRow(label, edit);
    return edit;
}

QComboBox* ExperimentDialog::addChoice(const QString& option, const QString& label,
                                       const QStringList& items) {
    auto* box = new QComboBox(this);
    box->setObjectName(QStringLiteral("choice_") + option);
    box->addItems(items); // the first is the default, as on the command line
    box->setToolTip(QStringLiteral("--") + option);
    choices_[option] = box;
    form_->addRow(label, box);
    return box;
}

QLineEdit* ExperimentDialog::field(const QString& option) const {
    const auto it = fields_.find(option);
    return it == fields_.end() ? nullptr : it->second;
}

QComboBox* ExperimentDialog::choice(const QString& option) const {
    const auto it = choices_.find(option);
    return it == choices_.end() ? nullptr : it->second;
}

QCheckBox* ExperimentDialog::controllerBox(const QString& name) const {
    const auto it = controllers_.find(name);
    return it == controllers_.end() ? nullptr : it->second;
}

QString ExperimentDialog::message() const {
    return message_->text();
}

void ExperimentDialog::refuse(const QString& why) {
    message_->setText(tr("Refused: %1").arg(why));
}

ExperimentDialog::Request ExperimentDialog::make() const {
    Request r;
    r.setup.name = nameOf(kind_).toStdString();
    r.setup.seeds.clear();
    const int seeds = parseCount(field("seeds")->text(), kSeedsLimit);
    for (int s = 1; s <= seeds; ++s) {
        r.setup.seeds.push_back(static_cast<std::uint64_t>(s));
    }
    r.setup.steps = parseCount(field("steps")->text(), kStepsLimit);
    r.setup.workers = parseCount(field("workers")->text(), kWorkersLimit);
    switch (kind_) {
    case Kind::Table1: {
        Table1Spec spec;
        spec.swingTimes = parseSwingTimes(field("swing-times")->text());
        spec.stepLength_m = parseNumber(field("step-length")->text(), kStepLengthLimit);
        spec.controller = choice("controller")->currentText().toStdString();
        spec.reference = choice("reference")->currentText().toStdString();
        r.needsSvr = spec.controller == "svr";
        r.body = table1Body(spec);
        break;
    }
    case Kind::Table2: {
        Table2Spec spec;
        spec.controllers.clear();
        for (const QString& c : Table2Spec{}.controllers) {
            if (controllers_.at(c)->isChecked()) {
                spec.controllers << c;
            }
        }
        checkControllers(spec.controllers); // none ticked: refused
        r.needsSvr = spec.controllers.contains("svr");
        r.body = table2Body(spec);
        break;
    }
    case Kind::Sweep: {
        SweepSpec spec;
        spec.alpha = parseGridOf(field("alpha")->text(), kAlphaGridLimit);
        spec.h = parseGridOf(field("h")->text(), kHGridLimit);
        spec.stepLength_m = parseNumber(field("step-length")->text(), kStepLengthLimit);
        spec.swingTime_s = parseNumber(field("swing-time")->text(), kSwingTimeLimit);
        spec.controller = choice("controller")->currentText().toStdString();
        r.needsSvr = spec.controller == "svr";
        r.body = sweepBody(spec);
        break;
    }
    case Kind::Figures:
        r.needsSvr = true;
        r.body = figuresBody();
        break;
    }
    r.setup.folder = field("output")->text().toStdString(); // as typed, never trimmed
    if (r.setup.folder.empty()) {
        throw ExperimentUsageError("--output: an empty folder name");
    }
    return r;
}

std::optional<ExperimentDialog::Request> ExperimentDialog::request() {
    try {
        Request r = make();
        message_->clear();
        return r;
    } catch (const ExperimentUsageError& e) {
        refuse(QString::fromUtf8(e.what()));
        return std::nullopt;
    }
}

void ExperimentDialog::take() {
    if (const auto r = request()) {
        emit runAsked(*r);
    }
}

} // namespace zmp::widgets
