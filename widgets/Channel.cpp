#include "widgets/Channel.h"

#include "robot/Kinematics.h"

namespace zmp::widgets {

namespace {
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

robot::Side supportSide(const session::LoopSample& s) {
    return s.supportFoot == session::Foot::Left ? robot::Side::Left : robot::Side::Right;
}

Channel angle(Channel::Id id, const char* name, double normaliser) {
    return {id, QString::fromUtf8(name), QStringLiteral("°"), kDegPerRad, normaliser};
}
} // namespace

double designedTorsoPitch(const session::LoopSample& s) {
    // torso = −(hip + knee + ankle) of the support leg, and the command added the torso share
    // at the hips and the ankle share at the ankles: the design is the command's pitch plus both.
    return robot::Kinematics::torsoPitch(s.jointCommand_rad, supportSide(s)) +
           s.torsoCorrection_rad + s.ankleCorrection_rad;
}

double designedSupportAnkle(const session::LoopSample& s) {
    return s.jointCommand_rad[robot::index(robot::leg(supportSide(s)).ankle)] -
           s.ankleCorrection_rad;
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
    case Id::ThetaTorsoDesigned:
        return designedTorsoPitch(s);
    case Id::ThetaAnkle:
        return s.thetaAnkle_rad;
    case Id::ThetaAnkleDesigned:
        return designedSupportAnkle(s);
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
        {Channel::Id::XComRef, QStringLiteral("X_CoM reference"), QStringLiteral("mm"), 1000.0,
         n.xZmpM},
    };
}

std::vector<Channel> lateralChannels(const Normalisation& n) {
    return {angle(Channel::Id::ThetaLateral, "θ lateral", n.lateralRad)};
}

std::vector<Channel> torsoChannels(const Normalisation& n) {
    return {angle(Channel::Id::ThetaTorso, "θ torso", n.torsoRad),
            angle(Channel::Id::ThetaTorsoDesigned, "θ torso designed", n.torsoRad)};
}

std::vector<Channel> ankleChannels(const Normalisation& n) {
    return {angle(Channel::Id::ThetaAnkle, "θ ankle", n.ankleRad),
            angle(Channel::Id::ThetaAnkleDesigned, "θ ankle designed", n.ankleRad)};
}

std::vector<PlotChannels> livePlotChannels(const Normalisation& n) {
    return {
        {QStringLiteral("X_ZMP"), QStringLiteral("mm"), zmpChannels(n)},
        {QStringLiteral("θ lateral"), QStringLiteral("°"), lateralChannels(n)},
        {QStringLiteral("θ torso"), QStringLiteral("°"), torsoChannels(n)},
        {QStringLiteral("θ ankle"), QStringLiteral("°"), ankleChannels(n)},
    };
}

} // namespace zmp::widgets
