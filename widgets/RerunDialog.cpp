#include "widgets/RerunDialog.h"

#include "loop/BalanceParameters.h"
#include "widgets/ParameterPanel.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include <algorithm>
#include <array>

namespace zmp::widgets {

namespace {
// The step plan: the recorded robot walked it, so a re-run keeps it (it is open loop).
constexpr std::array kRecordedPlan = {loop::param::kStepLength, loop::param::kSwingTime,
                                      loop::param::kDsp};
} // namespace

RerunDialog::RerunDialog(const loop::ParameterSet& recorded, const robot::RobotDescription& robot,
                         ControllerPanel::Model svr, const QString& session, QWidget* parent)
    : QDialog(parent)
    , recorded_(recorded) {
    setObjectName("rerunDialog");
    setWindowTitle(tr("Re-run %1 with other parameters").arg(session));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(
        tr("Open loop: the recorded sensor frames go through a fresh pipeline with these "
           "parameters; the robot's motion stays the recorded one. The values shown are those "
           "the recording started with; changes made during the walk are replayed where they "
           "happened, except for the parameters changed here, which hold for the whole walk. "
           "The step length and timing are the recording's."),
        this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    panel_ = new ParameterPanel(recorded, robot, this);
    panel_->controllerPanel()->setRunning(std::move(svr));
    // Re-run takes the values: the panel's own Apply and Revert would send nothing here.
    for (const char* name : {"applyButton", "revertButton"}) {
        if (auto* button = panel_->findChild<QPushButton*>(QString::fromLatin1(name))) {
            button->hide();
        }
    }
    // Shown, not offered: the recorded robot walked this plan.
    for (const char* name : kRecordedPlan) {
        panel_->lock(name, tr("the recording's"));
    }
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(panel_);
    scroll->setWidgetResizable(true);
    layout->addWidget(scroll, 1);
    message_ = new QLabel(this);
    message_->setObjectName("rerunMessage");
    message_->setWordWrap(true);
    layout->addWidget(message_);
    auto* buttons = new QDialogButtonBox(this);
    rerun_ = buttons->addButton(tr("Re-run"), QDialogButtonBox::AcceptRole);
    rerun_->setObjectName("rerunButton");
    rerun_->setDefault(true);
    auto* close = buttons->addButton(QDialogButtonBox::Close);
    layout->addWidget(buttons);
    connect(rerun_, &QPushButton::clicked, this, [this] {
        if (running_) {
            emit cancelAsked();
        } else {
            take();
        }
    });
    connect(close, &QPushButton::clicked, this, &QDialog::reject);
    resize(620, 640); // within 1366 x 768 with its frame
}

QString RerunDialog::message() const {
    return message_->text();
}

void RerunDialog::setMessage(const QString& text, bool problem) {
    message_->setText(text);
    message_->setStyleSheet(problem ? QStringLiteral("color: #b00020") : QString());
}

void RerunDialog::setRunning(bool running) {
    running_ = running;
    rerun_->setText(running ? tr("Cancel re-run") : tr("Re-run"));
    panel_->setEnabled(!running);
}

void RerunDialog::take() {
    // The panel's own checks: every typed value within its range, a reference that can be
    // made of them; a refused value stays as typed, marked, and nothing runs. Nothing is sent
    // (there is no robot): the fields stay marked as edited, never "sent".
    if (const auto problem = panel_->takeTyped()) {
        setMessage(tr("Not re-run: %1.").arg(*problem), true);
        return;
    }
    const loop::ParameterModel& model = recorded_.model();
    const loop::ParameterSet edited = panel_->pendingSet();
    Choice choice;
    for (std::size_t i = 0; i < model.specs().size(); ++i) {
        const auto& spec = model.specs()[i];
        if (edited.value(i) == recorded_.value(i)) {
            continue;
        }
        if (std::find(kRecordedPlan.begin(), kRecordedPlan.end(), spec.name) !=
            kRecordedPlan.end()) {
            setMessage(tr("Not re-run: %1 is the recording's (the robot walked it); a re-run "
                          "changes what the pipeline computes, not the steps")
                           .arg(QString::fromStdString(spec.name)),
                       true);
            return;
        }
        if (spec.isChoice()) {
            choice.choices[spec.name] = edited.choice(spec.name);
        } else {
            choice.values[spec.name] = edited.value(i);
        }
    }
    const auto* controller = panel_->controllerPanel();
    choice.svr = controller->pending() ? controller->pending() : controller->running();
    choice_ = std::move(choice);
    setMessage(QString(), false);
    emit rerunAsked();
}

} // namespace zmp::widgets
