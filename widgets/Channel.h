#pragma once

#include "robot/RobotDescription.h"
#include "session/LoopSample.h"

#include <QString>
#include <vector>

namespace zmp::widgets {

/// The scale the paper plots its signals on (section V) has one home: the robot description's
/// normalisation (robot::Normalisation), e.g. robot::paperRobot().normalisation.
using robot::Normalisation;

/// One plottable quantity of a loop sample, in SI, with what divides it for the normalised
/// view and what multiplies it for the physical view (degrees, millimetres at this edge).
struct Channel {
    enum class Id { XZmp, XZmpRef, XComRef, ThetaTorso, ThetaAnkle, ThetaLateral, Correction };
    Id id;
    QString name;         ///< legend text
    QString unit;         ///< physical unit shown ("mm", "°")
    double physicalScale; ///< SI -> shown unit
    double normaliser;    ///< SI value of one normalised unit

    double si(const session::LoopSample& s) const;
};

/// The channels of the two live plots, for this normalisation.
std::vector<Channel> zmpChannels(const Normalisation& n);
std::vector<Channel> angleChannels(const Normalisation& n);

} // namespace zmp::widgets
