#pragma once

#include "loop/ParameterSet.h"
#include "loop/PendingParameters.h"
#include "robot/RobotDescription.h"
#include "widgets/ControllerPanel.h"

#include <QWidget>

#include <optional>
#include <vector>

class QAction;
class QLabel;
class QPushButton;

namespace zmp::widgets {

class ReferencePreview;

/// The operator's tuning (issue 13): an editor per parameter of the model, made from its
/// metadata (name, unit, range, decimals, description). Edits build a pending set
/// (loop::PendingParameters), shown field by field as pending against the running set; Apply
/// (the button, Ctrl+Return) sends it whole, Revert returns to the running set. A typed value
/// outside its range is refused where it was typed, with the range, and nothing is sent. Each
/// field says whether it acts at once or at the next step boundary, and stays marked from Apply
/// until the loop reports its version in force (setAppliedVersion). A preview plots the pending
/// reference over the running one; fields that the chosen reference or controller does not use
/// are disabled; the SVR model is part of the pending set (ControllerPanel). Presets are JSON
/// files (loop::preset).
class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    ParameterPanel(loop::ParameterSet running, const robot::RobotDescription& robot,
                   QWidget* parent = nullptr);

    /// The set the loop last reported in force.
    const loop::ParameterSet& running() const { return pending_.running(); }
    /// The pending value of `name` (as edited; the running one when not edited).
    double pendingValue(const std::string& name) const;
    /// The pending values as a set of the running set's model (its version means nothing), to
    /// change a few of them and give it back: setPending(pendingSet().with("alpha", a)).
    loop::ParameterSet pendingSet() const;
    /// Whether anything (a parameter or the SVR model) is edited and not sent.
    bool hasPendingChanges() const;
    /// The editor of `name` (a ParameterField or a QComboBox), for tests and shortcuts.
    QWidget* editor(const std::string& name) const;
    /// Apply, with its shortcut Ctrl+Return (for the window's menu).
    QAction* applyAction() const { return applyAction_; }
    /// Revert (for the window's menu).
    QAction* revertAction() const { return revertAction_; }
    ReferencePreview* preview() const { return preview_; }
    ControllerPanel* controllerPanel() const { return controller_; }
    /// The text of the panel's message line (a refusal, a preset saved or loaded).
    QString message() const;

    /// Makes `values` of `set` (same model) the pending values, e.g. α_e and H_e estimated from
    /// a session; all or nothing: false, with the reason in *error and shown, when one is
    /// refused.
    bool setPending(const loop::ParameterSet& set, QString* error = nullptr);
    /// The pending values as JSON (loop::parametersJson), e.g. for the settings.
    QString toJson() const;
    /// Makes the JSON's values (loop::parametersFromJson) the pending ones; all or nothing.
    bool fromJson(const QString& json, QString* error = nullptr);
    /// Takes what is typed in every field into the pending set and checks it, sending nothing:
    /// why it cannot be used (a field refused, marked where it was typed, or a reference that
    /// cannot be made of the values), or nothing when it can.
    std::optional<QString> takeTyped();
    /// Shows `name` but makes it not editable, its mark saying `why` (in a re-run the step
    /// plan is the recording's).
    void lock(const std::string& name, const QString& why);
    /// Writes the pending set to a preset file; false (and why, shown) when it cannot.
    bool savePreset(const QString& path);
    /// Makes a preset file's values the pending ones; a bad file changes nothing (false, shown).
    bool loadPreset(const QString& path);

public slots:
    /// Sends the pending set whole (edited() and, with a new SVR model, svrChosen()); nothing
    /// when a field is refused or the reference cannot be made of the pending values.
    void apply();
    /// The pending values become the running ones again.
    void revert();
    /// The loop reports the newest version wholly in force (BalanceLoop::parametersApplied).
    void setAppliedVersion(quint32 version);
    /// The SVR model the loop uses now.
    void setRunningModel(zmp::widgets::ControllerPanel::Model model);
    void savePresetAs();
    void loadPresetFrom();

signals:
    void edited(zmp::loop::ParameterSetPtr set);
    void svrChosen(zmp::widgets::ControllerPanel::Model model);

private:
    QWidget* makeEditor(std::size_t index);
    QWidget* makeRow(std::size_t index);
    QWidget* makeButtons();
    void onEntered(std::size_t index);
    void onChosen(std::size_t index, int choice);
    /// Takes what is typed in every field; false when a field is refused.
    bool commitFields();
    void showPendingValues();
    void showMessage(const QString& text, bool problem);
    void refresh();
    bool takeAll(const std::function<std::vector<double>()>& values, QString* error);

    loop::PendingParameters pending_;
    std::vector<QWidget*> editors_;
    std::vector<QLabel*> labels_;
    std::vector<QLabel*> marks_;
    std::vector<QLabel*> problems_;
    std::vector<QString> locked_; ///< why a field cannot be edited here, or empty
    QLabel* status_ = nullptr;
    QLabel* message_ = nullptr;
    QPushButton* applyButton_ = nullptr;
    QPushButton* revertButton_ = nullptr;
    QAction* applyAction_ = nullptr;
    QAction* revertAction_ = nullptr;
    ReferencePreview* preview_ = nullptr;
    ControllerPanel* controller_ = nullptr;
    QString presetFolder_;
};

} // namespace zmp::widgets
