// Planar forward and inverse kinematics, against closed forms of simple postures (straight legs,
// a symmetric crouch, a lean, a lifted leg) and the paper's ω_n = 6.02 rad/s (section III).
#include "robot/DescriptionLoader.h"
#include "robot/Kinematics.h"
#include "robot/LegInverseKinematics.h"

#include <QtTest>

#include <cmath>

using namespace zmp::robot;

namespace {

constexpr double kTol = 1e-12;

bool near(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double tol = kTol) {
    return (a - b).norm() < tol;
}

QByteArray show(const Eigen::Vector2d& v) {
    return QByteArray::number(v.x(), 'g', 12) + ", " + QByteArray::number(v.y(), 'g', 12);
}

JointAngles bothLegs(double hip, double knee, double ankle, double lateral = 0) {
    JointAngles q{};
    for (const Side s : {Side::Left, Side::Right}) {
        q[index(leg(s).hip)] = hip;
        q[index(leg(s).knee)] = knee;
        q[index(leg(s).ankle)] = ankle;
    }
    q[index(JointId::Lateral)] = lateral;
    return q;
}

} // namespace

class TestKinematics : public QObject {
    Q_OBJECT

    const RobotDescription d_ = paperRobot();
    const Kinematics fk_{d_};
    const double thigh_ = d_.link(LinkId::LeftThigh).lengthM;
    const double shank_ = d_.link(LinkId::LeftShank).lengthM;
    const double ankleH_ = d_.feet.ankleHeightM;
    const double ankleX_ = d_.feet.ankleXM;

private slots:
    void zeroPostureIsAStraightColumn() {
        const RobotPose p = fk_.solve(JointAngles{}, Side::Left);
        const double hipZ = ankleH_ + shank_ + thigh_;
        QVERIFY(near(p.links[index(LinkId::Torso)].positionM, {ankleX_, hipZ}));
        QVERIFY(near(p.links[index(LinkId::LeftFoot)].positionM, {ankleX_, ankleH_}));
        QVERIFY(near(p.links[index(LinkId::Pendulum)].positionM,
                     {ankleX_, hipZ + d_.link(LinkId::Torso).lengthM}));
        QVERIFY(near(p.soles[index(Side::Right)].positionM, {0, 0}));
        QCOMPARE(p.torsoPitchRad, 0.0);
        // Every link upright: its CoM height is the height of its frame plus its offset.
        const std::array<double, kLinkCount> frameZ{hipZ,
                                                    hipZ + d_.link(LinkId::Torso).lengthM,
                                                    hipZ,
                                                    ankleH_ + shank_,
                                                    ankleH_,
                                                    hipZ,
                                                    ankleH_ + shank_,
                                                    ankleH_};
        double mz = 0;
        double mx = 0;
        for (std::size_t i = 0; i < kLinkCount; ++i) {
            mz += d_.links[i].massKg * (frameZ[i] + d_.links[i].comM.z());
            mx += d_.links[i].massKg * (ankleX_ + d_.links[i].comM.x());
        }
        QVERIFY2(near(p.comM, {mx / 2.3, mz / 2.3}), show(p.comM));
    }

    void homePostureGivesThePapersNaturalFrequency() {
        // Section III: ω_n = 6.02 rad/s, so z_c = g / ω_n² ≈ 0.27 m; the CoM over the foot.
        const double wn = standingNaturalFrequency(d_);
        QVERIFY2(std::abs(wn - 6.02) < 0.01, QByteArray::number(wn));
        const RobotPose p = fk_.solve(d_.homePosture(), Side::Left);
        QVERIFY2(std::abs(p.comM.y() - 0.27) < 0.005, show(p.comM));
        QVERIFY2(std::abs(p.comM.x()) < 0.005, show(p.comM));
        // 0.5 m tall (section II) when standing straight, a little less crouched.
        const RobotPose straight = fk_.solve(JointAngles{}, Side::Left);
        const double top = straight.links[index(LinkId::Pendulum)].positionM.y() +
                           d_.link(LinkId::Pendulum).lengthM;
        QVERIFY(std::abs(top - 0.5) < kTol);
    }

    void symmetricCrouchKeepsTheTorsoUprightOverTheAnkles() {
        for (const double a : {0.1, 0.3, 0.6}) {
            const RobotPose p = fk_.solve(bothLegs(-a, 2 * a, -a), Side::Left);
            QVERIFY(std::abs(p.torsoPitchRad) < kTol);
            // Equal thigh and shank: the knee lies ahead of the hip–ankle line, the hip over the
            // ankle, at ankle height + (thigh + shank) cos a.
            QVERIFY2(near(p.links[index(LinkId::Torso)].positionM,
                          {ankleX_, ankleH_ + (thigh_ + shank_) * std::cos(a)}),
                     show(p.links[index(LinkId::Torso)].positionM));
            QVERIFY(near(p.links[index(LinkId::LeftShank)].positionM,
                         {ankleX_ + shank_ * std::sin(a), ankleH_ + shank_ * std::cos(a)}));
            QVERIFY(near(p.soles[index(Side::Right)].positionM, {0, 0}));
            QVERIFY(std::abs(p.soles[index(Side::Right)].pitchRad) < kTol);
        }
    }

    void hipRotationLeansTheTorso() {
        // Legs straight and vertical, both hips at −θ: the torso pitches forward by θ about the
        // hip, so its CoM (cx, cz) moves to (cx cos θ + cz sin θ, −cx sin θ + cz cos θ).
        const double theta = 0.2;
        const RobotPose p = fk_.solve(bothLegs(-theta, 0, 0), Side::Left);
        QVERIFY(std::abs(p.torsoPitchRad - theta) < kTol);
        const Eigen::Vector3d c = d_.link(LinkId::Torso).comM;
        const double hipZ = ankleH_ + shank_ + thigh_;
        QVERIFY(near(p.linkComM[index(LinkId::Torso)],
                     {ankleX_ + c.x() * std::cos(theta) + c.z() * std::sin(theta),
                      hipZ - c.x() * std::sin(theta) + c.z() * std::cos(theta)}));
        QVERIFY(near(Eigen::Vector2d(p.linkComM[index(LinkId::LeftShank)]),
                     {ankleX_ + d_.link(LinkId::LeftShank).comM.x(),
                      ankleH_ + shank_ + d_.link(LinkId::LeftShank).comM.z()}));
    }

    void liftedLegSwingsItsFootForward() {
        // Stand on the left, swing the straight right leg forward by φ (hip −φ): its ankle moves
        // on a circle of radius thigh + shank about the hip; the foot pitches with it.
        const double phi = 0.35;
        JointAngles q{};
        q[index(JointId::RightHip)] = -phi;
        const RobotPose p = fk_.solve(q, Side::Left);
        const double l = thigh_ + shank_;
        const Eigen::Vector2d hip(ankleX_, ankleH_ + l);
        QVERIFY(near(p.links[index(LinkId::RightFoot)].positionM,
                     hip + Eigen::Vector2d(l * std::sin(phi), -l * std::cos(phi))));
        QVERIFY(std::abs(p.soles[index(Side::Right)].pitchRad + phi) < kTol);
        QCOMPARE(p.torsoPitchRad, 0.0);
    }

    void pendulumChangesOnlyItsHeight() {
        // Turning about x, the pendulum's CoM drops by com_z (1 − cos θ); the whole CoM drops by
        // m_p / M of that and does not move along x.
        const double theta = 55 * std::numbers::pi / 180;
        const RobotPose up = fk_.solve(d_.homePosture(), Side::Left);
        JointAngles q = d_.homePosture();
        q[index(JointId::Lateral)] = theta;
        const RobotPose side = fk_.solve(q, Side::Left);
        const Link& pend = d_.link(LinkId::Pendulum);
        const double drop = pend.comM.z() * (1 - std::cos(theta));
        QVERIFY(near(side.linkComM[index(LinkId::Pendulum)],
                     up.linkComM[index(LinkId::Pendulum)] - Eigen::Vector2d(0, drop)));
        QVERIFY(near(side.comM, up.comM - Eigen::Vector2d(0, drop * pend.massKg / 2.3)));
    }

    void supportFootSetsTheFrame() {
        // Mirror the legs and stand on the other foot: the same pose with the legs swapped.
        JointAngles q{};
        q[index(JointId::LeftHip)] = -0.3;
        q[index(JointId::LeftKnee)] = 0.5;
        q[index(JointId::LeftAnkle)] = -0.1;
        q[index(JointId::RightHip)] = 0.2;
        q[index(JointId::RightKnee)] = 0.1;
        q[index(JointId::RightAnkle)] = -0.15;
        JointAngles mirrored = q;
        for (std::size_t j = 0; j < 3; ++j) {
            std::swap(mirrored[j], mirrored[j + 3]);
        }
        const RobotPose a = fk_.solve(q, Side::Left);
        const RobotPose b = fk_.solve(mirrored, Side::Right);
        QVERIFY(near(a.comM, b.comM));
        QVERIFY(near(a.soles[index(Side::Right)].positionM, b.soles[index(Side::Left)].positionM));
        QVERIFY(std::abs(a.torsoPitchRad - b.torsoPitchRad) < kTol);
        QVERIFY(std::abs(a.torsoPitchRad - (0.3 - 0.5 + 0.1)) < kTol);
        QVERIFY(near(a.soles[index(Side::Left)].positionM, {0, 0}));
    }

    void solveFromTorsoPlacesTheTorso() {
        const PlanarPose torso{{0.4, 0.3}, 0.1};
        RobotPose p;
        fk_.solveFromTorso(d_.homePosture(), torso, p);
        QVERIFY(near(p.links[index(LinkId::Torso)].positionM, torso.positionM));
        QCOMPARE(p.torsoPitchRad, 0.1);
        QVERIFY(near(p.links[index(LinkId::LeftThigh)].positionM, torso.positionM));
    }

    void inverseOfAStraightLegIsZero() {
        const LegInverseKinematics ik(d_);
        const LegSolution s = ik.solve(Side::Right, {-ankleX_, -(thigh_ + shank_ + ankleH_)});
        QVERIFY(s.reached());
        QVERIFY(std::abs(s.angles.hipRad) < 1e-7);
        QVERIFY(std::abs(s.angles.kneeRad) < 1e-7); // acos near 1 loses half the digits
        QVERIFY(std::abs(s.angles.ankleRad) < 1e-7);
    }

    void inverseOfACrouch() {
        // Equal thigh and shank, foot right under the hip at depth (thigh + shank) cos a:
        // hip −a, knee 2a, ankle −a.
        const LegInverseKinematics ik(d_);
        for (const double a : {0.05, 0.3, 0.7}) {
            const LegSolution s =
                ik.solve(Side::Left, {-ankleX_, -(ankleH_ + (thigh_ + shank_) * std::cos(a))});
            QVERIFY(s.reached());
            QVERIFY(std::abs(s.angles.hipRad + a) < 1e-9);
            QVERIFY(std::abs(s.angles.kneeRad - 2 * a) < 1e-9);
            QVERIFY(std::abs(s.angles.ankleRad + a) < 1e-9);
        }
    }

    void inverseThenForwardReturnsTheTarget() {
        const LegInverseKinematics ik(d_);
        int reached = 0;
        for (const double torso : {-0.2, 0.0, 0.15}) {
            for (const double footPitch : {-0.1, 0.0, 0.2}) {
                for (double x = -0.08; x <= 0.08; x += 0.02) {
                    for (double z = -0.22; z <= -0.14; z += 0.02) {
                        const Eigen::Vector2d target(x, z);
                        const LegSolution s = ik.solve(Side::Right, target, torso, footPitch);
                        if (s.reach == LegReach::TooFar) {
                            continue;
                        }
                        JointAngles q{};
                        q[index(JointId::RightHip)] = s.angles.hipRad;
                        q[index(JointId::RightKnee)] = s.angles.kneeRad;
                        q[index(JointId::RightAnkle)] = s.angles.ankleRad;
                        RobotPose p;
                        fk_.solveFromTorso(q, {Eigen::Vector2d::Zero(), torso}, p);
                        QVERIFY2(near(p.soles[index(Side::Right)].positionM, target, 1e-12),
                                 show(target));
                        QVERIFY(std::abs(p.soles[index(Side::Right)].pitchRad - footPitch) < 1e-12);
                        QVERIFY(s.angles.kneeRad >= 0);
                        ++reached;
                    }
                }
            }
        }
        QVERIFY(reached > 200);
    }

    void outOfReachIsSaid() {
        const LegInverseKinematics ik(d_);
        const LegSolution far = ik.solve(Side::Left, {0.0, -0.3});
        QCOMPARE(far.reach, LegReach::TooFar);
        QVERIFY(!far.reached());
        QCOMPARE(far.angles.kneeRad, 0.0); // the straight leg, pointing at the target
        // Knee folded to 2.8 rad, past its 2.09 limit (the hip at −1.4 is within its own).
        const double r = (thigh_ + shank_) * std::cos(1.4);
        const LegSolution folded = ik.solve(Side::Left, {-ankleX_, -(r + ankleH_)});
        QCOMPARE(folded.reach, LegReach::BeyondLimits);
        QVERIFY(folded.limitingJoint.has_value());
        QCOMPARE(*folded.limitingJoint, JointId::LeftKnee);
        // A shank shorter than the thigh leaves a hole around the hip.
        RobotDescription shortShank = d_;
        shortShank.links[index(LinkId::LeftShank)].lengthM = 0.05;
        const LegSolution close =
            LegInverseKinematics(shortShank).solve(Side::Left, {-ankleX_, -(0.03 + ankleH_)});
        QCOMPARE(close.reach, LegReach::TooClose);
    }
};

QTEST_APPLESS_MAIN(TestKinematics)
#include "tst_Kinematics.moc"
