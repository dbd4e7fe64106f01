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
    enum class Id {
        XZmp,
        XZmpRef,
        XComRef,
        ThetaTorso,
        ThetaTorsoDesigned,
        ThetaAnkle,
        ThetaAnkleDesigned,
        ThetaLateral,
        Correction
    };
    Id id;
    QString name;         ///< legend text
    QString unit;         ///< physical unit shown ("mm", "°")
    double physicalScale; ///< SI -> shown unit
    double normaliser;    ///< SI value of one normalised unit

    double si(const session::LoopSample& s) const;
};

/// One of the live plots: what its axis shows and its channels (the first is the measured one).
struct PlotChannels {
    QString quantity; ///< the axis title without its unit ("X_ZMP", "θ torso")
    QString unit;     ///< physical unit of the axis
    std::vector<Channel> channels;
};

/// The designed angles (the paper's θ_torsoD and the ankle's design, Figs. 10-12): the gait's
/// joint angles before the balance corrections, taken back from what was sent (command =
/// design + correction shares, BalancePipeline::step). Exact unless a command was clamped at a
/// joint's limit, where they show the clamped command less the corrections.
double designedTorsoPitch(const session::LoopSample& s);
double designedSupportAnkle(const session::LoopSample& s);

/// The channels of the live plots, for this normalisation: X_ZMP with its references, and the
/// lateral, torso and ankle angles (the torso and ankle designed and actual).
std::vector<Channel> zmpChannels(const Normalisation& n);
std::vector<Channel> lateralChannels(const Normalisation& n);
std::vector<Channel> torsoChannels(const Normalisation& n);
std::vector<Channel> ankleChannels(const Normalisation& n);
/// The four plots in their order on the screen (the paper's Figs. 10-12, one axis each).
std::vector<PlotChannels> livePlotChannels(const Normalisation& n);

} // namespace zmp::widgets
