#pragma once

#include "session/LoopSample.h"

#include <QWidget>

class QLabel;
class QPushButton;

namespace zmp::widgets {

/// Which gait the robot walks (issue 8): the designed one or a gait cycle from a CSV file
/// (docs/gait.md, "Gait from file"), and the gait in use as the loop says it. The choice is
/// offered only while the robot is not walking (the loop would refuse it); what the loop takes
/// or refuses is shown by the window, not decided here.
class GaitSelector : public QWidget {
    Q_OBJECT
public:
    explicit GaitSelector(QWidget* parent = nullptr);

    /// The gait in use, as last shown.
    QString gaitInUse() const;

public slots:
    /// Shows the gait the loop walks (BalanceLoop::gaitDescription / gaitChanged).
    void setGaitInUse(const QString& description);
    /// Offers the choice only where the loop takes it: not while walking or stopping.
    void setState(zmp::session::LoopState state);
    /// Asks for a gait file with a file dialog, then requests it (nothing when cancelled).
    void chooseFile();

signals:
    void designedRequested();
    void fileRequested(const QString& path);

private:
    QLabel* inUse_ = nullptr;
    QPushButton* designed_ = nullptr;
    QPushButton* fromFile_ = nullptr;
    QString folder_; ///< where the file dialog opens: the last file's folder
};

} // namespace zmp::widgets
