#pragma once

#include "session/EstimatedParameters.h"
#include "session/SessionEstimates.h"

#include <QDialog>
#include <QString>
#include <QStringList>

class QLabel;
class QPushButton;
class QVBoxLayout;

namespace zmp::widgets {

class ParameterPanel;

/// What the estimate dialog and the H-law editor share: not modal (the emergency stop stays in
/// reach), a line naming the sessions shown, the dialog's own content, a message line saying
/// what the last action did, and the buttons: Other sessions…, the dialog's action, Close.
class SessionAnalysisDialog : public QDialog {
    Q_OBJECT
public:
    /// Shows `estimates` (replacing what was shown).
    virtual void setEstimates(session::SessionEstimates estimates) = 0;
    /// Says that `paths` are being read (nothing shown, the action disabled).
    virtual void setReading(const QStringList& paths) = 0;
    /// The outcome of the last action (what was put in, left out, or refused).
    QString message() const;

signals:
    /// The operator asks for other sessions ("Other sessions…").
    void chooseSessions();

protected:
    /// `name` prefixes the children's object names ("estimate": "estimateMessage").
    SessionAnalysisDialog(const QString& name, const QString& title, QWidget* parent);

    /// The layout to add the dialog's content to, below the sources line.
    QVBoxLayout* content() const { return content_; }
    /// Adds the message line and the buttons below the content; returns the action's button.
    QPushButton* finish(const QString& action, const QString& tooltip);
    void setSources(const QString& text);
    /// Says that `paths` are being read.
    void showReading(const QStringList& paths);
    void setMessage(const QString& text);
    /// Makes `plan`'s set `panel`'s pending one, saying so in the message line. Refused (and
    /// said) when nothing is in it, when the panel refuses it, or when a field holds text typed
    /// and not entered: putting values in shows every field anew, and a value the operator typed
    /// is never silently replaced.
    bool putPending(ParameterPanel& panel, const session::EstimatedParameters& plan);

private:
    QString name_;
    QVBoxLayout* content_ = nullptr;
    QLabel* sources_ = nullptr;
    QLabel* message_ = nullptr;
};

} // namespace zmp::widgets
