#include "Figures.h"

#include "gait/Reference.h"
#include "session/PerformanceIndexes.h"
#include "session/SessionReader.h"

#include <cmath>
#include <numbers>

namespace zmp::experiment {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// The paper's Fig. 3 values (equations.md).
gait::ReferenceParameters paperValues(gait::ReferenceKind kind) {
    gait::ReferenceParameters p;
    p.kind = kind;
    p.stepLength = 0.07;
    p.halfFoot = 0.055;
    p.stepTime = 1.0;
    p.omega = 6.02;
    p.dsp = 20;
    p.alpha = 0.1;
    p.swingTime = 2.0;
    return p;
}

std::vector<double> times(double from, double to, double dt) {
    std::vector<double> t;
    const int n = static_cast<int>(std::lround((to - from) / dt));
    for (int i = 0; i <= n; ++i) {
        t.push_back(from + i * dt); // from the start, not by adding: no drift
    }
    return t;
}

FigureCurve curveOf(const gait::Reference& r, const std::vector<double>& t, bool com,
                    const QString& name) {
    FigureCurve c{name, t, {}};
    for (double x : t) {
        const auto p = r.at(x);
        c.y.push_back(com ? p.world.com : p.world.zmp);
    }
    return c;
}

} // namespace

QString FigureData::csv() const {
    QString out = xTitle;
    for (const FigureCurve& c : curves) {
        out += QLatin1Char(',') + c.name;
    }
    out += QLatin1Char('\n');
    if (curves.empty()) {
        return out;
    }
    for (std::size_t i = 0; i < curves.front().x.size(); ++i) {
        out += QString::number(curves.front().x[i], 'g', 10);
        for (const FigureCurve& c : curves) {
            out += QLatin1Char(',') + (i < c.y.size() ? QString::number(c.y[i], 'g', 10) : "");
        }
        out += QLatin1Char('\n');
    }
    return out;
}

FigureData figure3() {
    FigureData f;
    f.file = QStringLiteral("fig3-references");
    f.title = QStringLiteral("Fig. 3: the references and the CoM (B 0.07 m, b 0.055 m, T0 1 s, "
                             "ω_n 6.02 rad/s, DSP 20, α 0.1, H(2 s) by eq. 11)");
    f.xTitle = QStringLiteral("t (s)");
    f.yTitle = QStringLiteral("x, world frame (m)");
    const auto t = times(0, 3, 0.005);
    using K = gait::ReferenceKind;
    const gait::Reference fixed(paperValues(K::Fixed)), kurt(paperValues(K::Kurt)),
        shifted(paperValues(K::Shifted)), proposed(paperValues(K::Proposed));
    f.curves = {curveOf(fixed, t, false, "X_ZMP fixed (m)"),
                curveOf(kurt, t, false, "X_ZMP Kurt eq. 2 (m)"),
                curveOf(kurt, t, true, "X_CoM Kurt eq. 2 (m)"),
                curveOf(shifted, t, false, "X_ZMP shifted eq. 5 (m)"),
                curveOf(shifted, t, true, "X_CoM shifted eq. 4 (m)"),
                curveOf(proposed, t, false, "X_ZMP proposed eq. 8 (m)"),
                curveOf(proposed, t, true, "X_CoM proposed eq. 7 (m)")};
    return f;
}

FigureData figure6() {
    FigureData f;
    f.file = QStringLiteral("fig6-proposed-swing-times");
    f.title = QStringLiteral("Fig. 6: the proposed reference X_ZMP (eq. 8) over swing times, H "
                             "by eq. 11 (B 0.07 m, T0 1 s, α 0.1)");
    f.xTitle = QStringLiteral("t (s)");
    f.yTitle = QStringLiteral("X_ZMP, world frame (m)");
    const auto t = times(0, 3, 0.005);
    for (double ts : {1.0, 1.8, 2.4, 3.0, 4.0}) {
        auto p = paperValues(gait::ReferenceKind::Proposed);
        p.swingTime = ts;
        const gait::Reference r(p);
        f.curves.push_back(
            curveOf(r, t, false, QString("X_ZMP T_s %1 s H %2 (m)").arg(ts).arg(p.h(), 0, 'f', 3)));
    }
    return f;
}

std::vector<FigureData> walkFigures(const std::string& sessionPath, const QString& tag,
                                    const QString& caption) {
    session::SessionReader reader(sessionPath);
    std::vector<double> t, zmp, ref, ankle, torso, designed, lateral;
    reader.forEachSample(session::SampleRange::all(), [&](const session::LoopSample& s) {
        if (!session::isWalkingState(s.state)) {
            return;
        }
        t.push_back(s.gaitTime_s);
        zmp.push_back(s.xZmp_m);
        ref.push_back(s.xZmpRef_m);
        ankle.push_back(s.thetaAnkle_rad * kDegPerRad);
        torso.push_back(s.thetaTorso_rad * kDegPerRad);
        // What the gait asked of the torso: the measured pitch less the controller's share.
        designed.push_back((s.thetaTorso_rad - s.torsoCorrection_rad) * kDegPerRad);
        lateral.push_back(s.thetaLateral_rad * kDegPerRad);
    });
    const QString time = QStringLiteral("gait time (s)");
    std::vector<FigureData> out;
    out.push_back({"fig10-zmp-" + tag,
                   "Fig. 10: X_ZMP and X_ZMP_ref, " + caption,
                   time,
                   "x, support foot's frame (m)",
                   {{"X_ZMP measured (m)", t, zmp}, {"X_ZMP_ref (m)", t, ref}}});
    out.push_back({"fig11-ankle-" + tag,
                   "Fig. 11: support ankle angle, " + caption,
                   time,
                   "θ ankle (deg)",
                   {{"ankle (deg)", t, ankle}}});
    out.push_back({"fig12-torso-" + tag,
                   "Fig. 12: designed and actual torso, " + caption,
                   time,
                   "θ torso (deg)",
                   {{"torso designed (deg)", t, designed}, {"torso actual (deg)", t, torso}}});
    out.push_back({"fig12-lateral-" + tag,
                   "Lateral pendulum angle, " + caption,
                   time,
                   "θ lateral (deg)",
                   {{"lateral (deg)", t, lateral}}});
    return out;
}

} // namespace zmp::experiment
