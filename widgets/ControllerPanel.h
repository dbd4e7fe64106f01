#pragma once

#include "control/SvrFiles.h"

#include <QWidget>

#include <memory>

class QLabel;
class QPushButton;

namespace zmp::widgets {

/// The SVR model the balance loop uses (issue 13): the model's file, its support vectors and
/// kernel, and the training data its sidecar names; another model loaded from a file becomes
/// the pending model, sent with the pending parameters (ParameterPanel's Apply). A model file
/// that control::loadSvr refuses is shown with the reader's message and changes nothing. The
/// controller choice (SVR, PD, none, CoM-state PD) and the gains are parameters of the set.
class ControllerPanel : public QWidget {
    Q_OBJECT
public:
    using Model = std::shared_ptr<const control::LoadedSvr>;

    explicit ControllerPanel(QWidget* parent = nullptr);

    /// The model in the loop (nullptr: none loaded).
    Model running() const { return running_; }
    /// The model loaded and not applied yet (nullptr: none).
    Model pending() const { return pending_; }
    /// The reason the last file was refused, or "".
    QString refusal() const;
    /// The model text shown, for tests.
    QString description() const;

public slots:
    /// The model the loop has (the session's default model at start).
    void setRunning(Model model);
    /// Reads a model (and its scale and sidecar); refused: the reader's message, nothing changes.
    bool loadModel(const QString& path);
    /// Asks for a model file, then loadModel().
    void chooseFile();
    /// The pending model was sent: it is the running one now.
    void pendingApplied();
    /// Forgets the pending model.
    void revert();

signals:
    /// The pending model changed (loaded, applied or reverted).
    void pendingChanged();

private:
    void updateText();

    Model running_;
    Model pending_;
    QLabel* text_ = nullptr;
    QLabel* refusal_ = nullptr;
    QPushButton* load_ = nullptr;
    QString folder_;
};

} // namespace zmp::widgets
