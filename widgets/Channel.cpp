#include "widgets/Channel.h"

namespace zmp::widgets {

namespace {
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
}

double Channel::si(const session::LoopSample& s) const {
    switch (id) {
    case Id::XZmp:
        return s.xZmp_m;
    case Id::XZmpRef:
        return s.xZmpRef_m;
    case Id::XComRef:
        return s.xComRef_m;
    case Id::ThetaTorso:
        return s.thetaTorso_rad;
    case Id::ThetaAnkle:
        return s.thetaAnkle_rad;
    case Id::ThetaLateral:
        return s.thetaLateral_rad;
    case Id::Correction:
        return s.correction_rad;
    }
    return 0.0;
}

std::vector<Channel> zmpChannels(const Normalisation& n) {
    return {
        {Channel::Id::XZmp, QStringLiteral("X_ZMP"), QStringLiteral("mm"), 1000.0, n.xZmpM},
        {Channel::Id::XZmpRef, QStringLiteral("X_ZMP reference"), QStringLiteral("mm"), 1000.0,
         n.xZmpM},
    };
}

std::vector<Channel> angleChannels(const Normalisation& n) {
    return {
        {Channel::Id::ThetaLateral, QStringLiteral("θ lateral"), QStringLiteral("°"), kDegPerRad,
         n.lateralRad},
        {Channel::Id::ThetaTorso, QStringLiteral("θ torso"), QStringLiteral("°"), kDegPerRad,
         n.torsoRad},
        {Channel::Id::ThetaAnkle, QStringLiteral("θ ankle"), QStringLiteral("°"), kDegPerRad,
         n.ankleRad},
    };
}

} // namespace zmp::widgets
