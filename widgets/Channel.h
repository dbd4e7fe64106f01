#pragma once

#include "session/LoopSample.h"

#include <QString>
#include <vector>

namespace zmp::widgets {

/// The scale the paper plots its signals on (section V): each unit is that many degrees or
/// metres. The robot description supplies the values; these defaults are the paper's.
struct Normalisation {
    double torso_rad = 25.0 * 3.14159265358979323846 / 180.0;
    double ankle_rad = 10.0 * 3.14159265358979323846 / 180.0;
    double lateral_rad = 55.0 * 3.14159265358979323846 / 180.0;
    double xs_m = 0.047; ///< X_S: the largest X_ZMP the sensors can see
};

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
