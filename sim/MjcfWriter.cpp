#include "sim/MjcfWriter.h"

#include "sim/StandingPose.h"

#include <array>
#include <locale>
#include <sstream>

namespace zmp::sim {

namespace mjcf {
std::string padGeom(std::size_t sensor) {
    return "pad_" + std::string(robot::sensorName(sensor));
}
std::string touchSite(std::size_t sensor) {
    return "touch_" + std::string(robot::sensorName(sensor));
}
} // namespace mjcf

namespace {

using robot::JointId;
using robot::LinkId;

/// Writes the XML with numbers in the C locale and enough digits to round-trip.
class Xml {
public:
    Xml() {
        out_.imbue(std::locale::classic());
        out_.precision(12);
    }
    std::ostringstream& os() { return out_; }
    std::string text() const { return out_.str(); }

    void indent(int depth) {
        for (int i = 0; i < depth; ++i) {
            out_ << "  ";
        }
    }

private:
    std::ostringstream out_;
};

std::ostream& operator<<(std::ostream& os, const Eigen::Vector3d& v) {
    return os << v.x() << ' ' << v.y() << ' ' << v.z();
}

struct Writer {
    const robot::RobotDescription& robot;
    const ModelOptions& options;
    Xml xml;

    void inertialAndBox(LinkId id, int depth, bool collides) {
        const robot::Link& link = robot.link(id);
        xml.indent(depth);
        xml.os() << "<inertial pos=\"" << link.comM << "\" mass=\"" << link.massKg
                 << "\" diaginertia=\"" << link.boxInertia() << "\"/>\n";
        xml.indent(depth);
        const int type = collides ? mjcf::kLinkType : 0;
        xml.os() << "<geom name=\"" << robot::name(id) << "\" type=\"box\" pos=\"" << link.comM
                 << "\" size=\"" << Eigen::Vector3d(link.sizeM / 2) << "\" contype=\"" << type
                 << "\" conaffinity=\"" << (collides ? mjcf::kFloorType : 0) << "\" material=\""
                 << (id == LinkId::Pendulum ? "battery" : "link") << "\"/>\n";
    }

    void servoJoint(JointId id, const char* axis, int depth) {
        const robot::Joint& joint = robot.joint(id);
        // Back-EMF of the servo's DC motor: a viscous torque that cancels the stall torque at the
        // servo's top speed, so the joint cannot outrun max_speed under its own drive.
        const double backEmf = joint.maxTorqueNm / joint.maxSpeedRadS;
        xml.indent(depth);
        xml.os() << "<joint name=\"" << robot::name(id) << "\" type=\"hinge\" axis=\"" << axis
                 << "\" range=\"" << joint.limits.minRad << ' ' << joint.limits.maxRad
                 << "\" armature=\"" << options.servoArmatureKgM2 << "\" damping=\"" << backEmf
                 << "\"/>\n";
    }

    void foot(robot::Side side, int depth) {
        const robot::Feet& feet = robot.feet;
        const robot::Link& footLink = robot.link(robot::leg(side).foot);
        // The sole plate, for the eye only: it never touches the ground.
        xml.indent(depth);
        xml.os() << "<geom name=\"" << robot::name(side) << "_sole\" type=\"box\" pos=\""
                 << -feet.ankleXM << " 0 " << -feet.ankleHeightM + feet.soleThicknessM / 2
                 << "\" size=\"" << footLink.lengthM / 2 << ' ' << feet.widthM / 2 << ' '
                 << feet.soleThicknessM / 2
                 << "\" contype=\"0\" conaffinity=\"0\" mass=\"0\" material=\"sole\"/>\n";
        const std::size_t first = robot::index(side) * robot::kSensorsPerFoot;
        for (std::size_t i = first; i < first + robot::kSensorsPerFoot; ++i) {
            const Eigen::Vector2d& p = robot.sensors[i].positionM;
            std::ostringstream pos;
            pos.imbue(std::locale::classic());
            pos.precision(12);
            pos << p.x() - feet.ankleXM << ' ' << p.y() << ' '
                << -feet.ankleHeightM + feet.padRadiusM;
            xml.indent(depth);
            xml.os() << "<geom name=\"" << mjcf::padGeom(i) << "\" type=\"sphere\" size=\""
                     << feet.padRadiusM << "\" pos=\"" << pos.str() << "\" contype=\""
                     << mjcf::kPadType << "\" conaffinity=\"" << mjcf::kFloorType
                     << "\" friction=\"" << options.padFriction
                     << " 0.005 0.0001\" mass=\"0\" material=\"pad\"/>\n";
            xml.indent(depth);
            xml.os() << "<site name=\"" << mjcf::touchSite(i) << "\" type=\"sphere\" size=\""
                     << feet.padRadiusM * options.touchSiteScale << "\" pos=\"" << pos.str()
                     << "\" rgba=\"1 0.5 0 0.3\"/>\n";
        }
    }

    void leg(robot::Side side, int depth) {
        const robot::Leg leg = robot::leg(side);
        const double y = (side == robot::Side::Left ? 0.5 : -0.5) * robot.hipSpacingM;
        xml.indent(depth);
        xml.os() << "<body name=\"" << robot::name(leg.thigh) << "\" pos=\"0 " << y << " 0\">\n";
        servoJoint(leg.hip, "0 1 0", depth + 1);
        inertialAndBox(leg.thigh, depth + 1, true);
        xml.indent(depth + 1);
        xml.os() << "<body name=\"" << robot::name(leg.shank) << "\" pos=\"0 0 "
                 << -robot.link(leg.thigh).lengthM << "\">\n";
        servoJoint(leg.knee, "0 1 0", depth + 2);
        inertialAndBox(leg.shank, depth + 2, true);
        xml.indent(depth + 2);
        xml.os() << "<body name=\"" << robot::name(leg.foot) << "\" pos=\"0 0 "
                 << -robot.link(leg.shank).lengthM << "\">\n";
        servoJoint(leg.ankle, "0 1 0", depth + 3);
        inertialAndBox(leg.foot, depth + 3, false);
        foot(side, depth + 3);
        xml.indent(depth + 2);
        xml.os() << "</body>\n";
        xml.indent(depth + 1);
        xml.os() << "</body>\n";
        xml.indent(depth);
        xml.os() << "</body>\n";
    }

    void actuators() {
        xml.os() << "  <actuator>\n";
        for (std::size_t j = 0; j < robot::kJointCount; ++j) {
            const auto id = static_cast<JointId>(j);
            const robot::Joint& joint = robot.joint(id);
            const double kp = joint.maxTorqueNm / options.servoSaturationErrorRad;
            const double kv = kp * options.servoDerivativeTimeS;
            // A position servo: torque = kp (ctrl − q) − kv q̇, clamped to the stall torque.
            xml.os() << "    <general name=\"" << robot::name(id) << "\" joint=\""
                     << robot::name(id) << "\" gaintype=\"fixed\" gainprm=\"" << kp
                     << "\" biastype=\"affine\" biasprm=\"0 " << -kp << ' ' << -kv
                     << "\" ctrlrange=\"" << joint.limits.minRad << ' ' << joint.limits.maxRad
                     << "\" forcerange=\"" << -joint.maxTorqueNm << ' ' << joint.maxTorqueNm
                     << "\"/>\n";
        }
        xml.os() << "  </actuator>\n";
    }

    void sensors() {
        xml.os() << "  <sensor>\n";
        for (std::size_t i = 0; i < robot::kSensorCount; ++i) {
            xml.os() << "    <touch name=\"" << robot::sensorName(i) << "\" site=\""
                     << mjcf::touchSite(i) << "\"/>\n";
        }
        xml.os() << "  </sensor>\n";
    }

    void homeKey() {
        const auto home = robot.homePosture();
        const RootPose root = standingRootPose(robot, home);
        xml.os() << "  <keyframe>\n    <key name=\"" << mjcf::kHomeKey << "\" qpos=\"" << root.xM
                 << ' ' << root.zM << ' ' << root.pitchRad;
        // qpos follows the tree: left leg, right leg, pendulum, which is the JointId order.
        for (const double q : home) {
            xml.os() << ' ' << q;
        }
        xml.os() << "\" ctrl=\"";
        for (std::size_t j = 0; j < home.size(); ++j) {
            xml.os() << (j ? " " : "") << home[j];
        }
        xml.os() << "\"/>\n  </keyframe>\n";
    }

    std::string write() {
        xml.os() << "<!-- Written by ZMP Console from the robot description '" << robot.name
                 << "' (docs/simulator.md).\n     Open it with: mujoco-simulate FILE -->\n"
                 << "<mujoco model=\"" << robot.name << "\">\n"
                 << "  <compiler angle=\"radian\" autolimits=\"true\" "
                    "inertiafromgeom=\"false\"/>\n"
                 << "  <option timestep=\"" << options.timestepS << "\" gravity=\"0 0 "
                 << -robot.gravityMS2 << "\"/>\n"
                 << "  <asset>\n"
                    "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" width=\"256\" "
                    "height=\"256\" rgb1=\"0.3 0.35 0.4\" rgb2=\"0.25 0.3 0.35\"/>\n"
                    "    <material name=\"ground\" texture=\"grid\" texrepeat=\"20 20\"/>\n"
                    "    <material name=\"link\" rgba=\"0.75 0.78 0.82 0.9\"/>\n"
                    "    <material name=\"battery\" rgba=\"0.2 0.4 0.8 1\"/>\n"
                    "    <material name=\"sole\" rgba=\"0.9 0.9 0.6 0.6\"/>\n"
                    "    <material name=\"pad\" rgba=\"0.1 0.1 0.1 1\"/>\n"
                    "  </asset>\n"
                 << "  <worldbody>\n"
                    "    <light pos=\"0 -1 2\" dir=\"0 0.5 -1\" directional=\"true\"/>\n"
                 << "    <geom name=\"" << mjcf::kFloor
                 << "\" type=\"plane\" size=\"5 5 0.1\" contype=\"" << mjcf::kFloorType
                 << "\" conaffinity=\"" << (mjcf::kPadType | mjcf::kLinkType)
                 << "\" material=\"ground\"/>\n"
                 << "    <body name=\"" << robot::name(LinkId::Torso) << "\" pos=\"0 0 "
                 << zeroPostureTorsoHeightM(robot) << "\">\n"
                 << "      <camera name=\"side\" mode=\"trackcom\" pos=\"0 -1.2 0.1\" "
                    "xyaxes=\"1 0 0 0 0 1\"/>\n"
                 // Three planar root joints keep the model in the sagittal plane.
                 << "      <joint name=\"" << mjcf::kRootX << "\" type=\"slide\" axis=\"1 0 0\"/>\n"
                 << "      <joint name=\"" << mjcf::kRootZ << "\" type=\"slide\" axis=\"0 0 1\"/>\n"
                 << "      <joint name=\"" << mjcf::kRootPitch
                 << "\" type=\"hinge\" axis=\"0 1 0\"/>\n";
        inertialAndBox(LinkId::Torso, 3, true);
        leg(robot::Side::Left, 3);
        leg(robot::Side::Right, 3);
        xml.os() << "      <body name=\"" << robot::name(LinkId::Pendulum) << "\" pos=\"0 0 "
                 << robot.link(LinkId::Torso).lengthM << "\">\n";
        servoJoint(JointId::Lateral, "1 0 0", 4);
        inertialAndBox(LinkId::Pendulum, 4, true);
        xml.os() << "      </body>\n    </body>\n  </worldbody>\n";
        actuators();
        sensors();
        homeKey();
        xml.os() << "</mujoco>\n";
        return xml.text();
    }
};

} // namespace

std::string writeMjcf(const robot::RobotDescription& robot, const ModelOptions& options) {
    Writer writer{robot, options, {}};
    return writer.write();
}

} // namespace zmp::sim
