#pragma once

#include "robot/RobotDescription.h"

class QMenu;
class QWidget;

namespace zmp::app {

class RecentSessions;

/// Experiments ▸ Table 1…, Table 2…, Sweep…: each asks its options (widgets::ExperimentDialog),
/// runs the experiment on the twin off the window's thread (experiment::BackgroundExperiment,
/// the same code as zmpctl experiment) and shows its progress, then its table, heat map and
/// sessions in a window of its own (widgets::ExperimentWindow); a session opens for replay
/// through `recent`. The live robot is not touched: the walks are on simulated robots of their
/// own.
namespace ExperimentsWiring {
void connect(QWidget& window, QMenu& menu, RecentSessions& recent,
             const robot::RobotDescription& robot);
}

} // namespace zmp::app
