#pragma once

#include "loop/ParameterSet.h"
#include "robot/RobotDescription.h"
#include "widgets/ControllerPanel.h"

#include <QDialog>

#include <map>
#include <optional>
#include <string>

class QLabel;
class QPushButton;

namespace zmp::widgets {

class ParameterPanel;

/// Asks for a what-if re-run's parameters (issue 14): the parameter panel of the live window,
/// filled with the values the recording started with (the "running" set is the recorded one),
/// so that the operator edits them as when tuning, a typed value refused where it is typed and
/// never replaced. Re-run takes the edited values; the step plan (length, swing and double
/// support times) is the recording's and cannot change, since the recorded robot walked it.
class RerunDialog : public QDialog {
    Q_OBJECT
public:
    /// What the operator changed from the recorded values.
    struct Choice {
        std::map<std::string, double> values;
        std::map<std::string, std::string> choices;
        ControllerPanel::Model svr; ///< the model for the svr controller (may be null)
    };

    RerunDialog(const loop::ParameterSet& recorded, const robot::RobotDescription& robot,
                ControllerPanel::Model svr, const QString& session, QWidget* parent = nullptr);

    ParameterPanel* panel() const { return panel_; }
    QPushButton* rerunButton() const { return rerun_; }
    /// The last choice taken by Re-run.
    const std::optional<Choice>& choice() const { return choice_; }
    /// The dialog's message line (a refusal, or the progress of a run).
    QString message() const;
    void setMessage(const QString& text, bool problem);
    /// While a re-run is under way the button cancels it.
    void setRunning(bool running);

signals:
    /// Re-run was pressed and the values were taken (choice()).
    void rerunAsked();
    /// Cancel was pressed while a re-run was under way.
    void cancelAsked();

private:
    void take();

    loop::ParameterSet recorded_;
    ParameterPanel* panel_ = nullptr;
    QPushButton* rerun_ = nullptr;
    QLabel* message_ = nullptr;
    std::optional<Choice> choice_;
    bool running_ = false;
};

} // namespace zmp::widgets
