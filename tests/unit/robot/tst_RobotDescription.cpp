// The robot description and its loader: the shipped file describes the paper's robot (section
// II's figures are the oracle), and every kind of bad file is refused with the JSON path of its
// first problem.
#include "robot/DescriptionLoader.h"

#include <nlohmann/json.hpp>

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>

using namespace zmp::robot;
using Json = nlohmann::json;
using Mutation = std::function<void(Json&)>;
Q_DECLARE_METATYPE(Mutation)

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Json paperJson() {
    return Json::parse(paperRobotJson());
}

/// The problem the loader reports for `text`, or "" when it accepts it.
std::string refusal(const std::string& text) {
    try {
        parseRobotDescription(text);
    } catch (const DescriptionError& e) {
        return e.what();
    }
    return {};
}

Json& jointNamed(Json& doc, const std::string& n) {
    for (auto& j : doc["joints"]) {
        if (j["name"] == n) {
            return j;
        }
    }
    throw std::logic_error("no joint " + n);
}

} // namespace

class TestRobotDescription : public QObject {
    Q_OBJECT
private slots:
    void paperRobotHasThePapersFigures() {
        const RobotDescription d = paperRobot();
        // Section II: 2.3 kg, 0.5 m tall, 7 servos.
        QCOMPARE(d.totalMassKg(), 2.3);
        const double height = d.feet.ankleHeightM + d.link(LinkId::LeftShank).lengthM +
                              d.link(LinkId::LeftThigh).lengthM + d.link(LinkId::Torso).lengthM +
                              d.link(LinkId::Pendulum).lengthM;
        QVERIFY(std::abs(height - 0.5) < 1e-12);
        // b = 0.055 m (half foot length), X_S = 0.047 m.
        QCOMPARE(d.link(LinkId::LeftFoot).lengthM, 0.11);
        QCOMPARE(d.link(LinkId::RightFoot).lengthM, 0.11);
        for (const auto& s : d.sensors) {
            QCOMPARE(std::abs(s.positionM.x()), 0.047);
        }
        QCOMPARE(d.normalisation.xZmpM, 0.047);
        // Normalisation of the plots: 25°, 10°, 55°.
        QCOMPARE(d.normalisation.torsoRad, 25 * kDeg);
        QCOMPARE(d.normalisation.ankleRad, 10 * kDeg);
        QCOMPARE(d.normalisation.lateralRad, 55 * kDeg);
        // Section V: 50 % torso, 50 % ankle divided by 2.76; a second-order Butterworth.
        QCOMPARE(d.controlSplit.torsoShare, 0.5);
        QCOMPARE(d.controlSplit.ankleShare, 0.5);
        QCOMPARE(d.controlSplit.ankleDivisor, 2.76);
        QCOMPARE(d.sensing.filterOrder, 2);
        // Each foot has two sensors ahead of its centre and two behind, two each side.
        for (std::size_t foot = 0; foot < 2; ++foot) {
            int ahead = 0;
            int left = 0;
            for (std::size_t i = 0; i < kSensorsPerFoot; ++i) {
                const auto& p = d.sensors[foot * kSensorsPerFoot + i].positionM;
                ahead += p.x() > 0 ? 1 : 0;
                left += p.y() > 0 ? 1 : 0;
            }
            QCOMPARE(ahead, 2);
            QCOMPARE(left, 2);
        }
    }

    void servoChannelsAreDistinct() {
        const RobotDescription d = paperRobot();
        for (std::size_t i = 0; i < kJointCount; ++i) {
            for (std::size_t k = i + 1; k < kJointCount; ++k) {
                QVERIFY(d.joints[i].servoChannel != d.joints[k].servoChannel);
            }
        }
    }

    void shippedFileIsTheCompiledInOne() {
        const RobotDescription shipped =
            loadRobotDescription(ZMP_SOURCE_DIR "/resources/robot/paper-robot.json");
        const RobotDescription builtIn = paperRobot();
        QCOMPARE(shipped.name, builtIn.name);
        QCOMPARE(shipped.totalMassKg(), builtIn.totalMassKg());
        QCOMPARE(shipped.homePosture(), builtIn.homePosture());
    }

    void boxInertiaOfACube() {
        // A uniform cube of side s about its centre: I = m s² / 6 on every axis.
        Link l;
        l.massKg = 0.6;
        l.sizeM = {0.1, 0.1, 0.1};
        const Eigen::Vector3d inertia = l.boxInertia();
        for (int i = 0; i < 3; ++i) {
            QVERIFY(std::abs(inertia[i] - 0.6 * 0.01 / 6) < 1e-15);
        }
    }

    void entriesInAnyOrderAndCommentsAreAccepted() {
        Json doc = paperJson();
        std::reverse(doc["joints"].begin(), doc["joints"].end());
        std::reverse(doc["sensors"].begin(), doc["sensors"].end());
        doc["feet"]["comment"] = "measured with calipers";
        const RobotDescription d = parseRobotDescription(doc.dump());
        QCOMPARE(d.homePosture(), paperRobot().homePosture());
        QCOMPARE(d.sensors[0].positionM, paperRobot().sensors[0].positionM);
    }

    void badFilesAreRefusedWithTheirPath_data() {
        QTest::addColumn<Mutation>("mutate");
        QTest::addColumn<QString>("expected");

        QTest::newRow("limits min > max") << Mutation([](Json& d) {
            d["joints"][3]["limits_rad"] = {{"min", 1.0}, {"max", 0.5}};
        }) << "joints[3].limits_rad: min > max";
        QTest::newRow("limits min = max") << Mutation([](Json& d) {
            d["joints"][0]["limits_rad"] = {{"min", 0.0}, {"max", 0.0}};
        }) << "joints[0].limits_rad: min = max";
        QTest::newRow("home outside limits")
            << Mutation([](Json& d) { jointNamed(d, "lateral")["home_rad"] = 1.5; })
            << "joints[6].home_rad: 1.5 is outside the joint's limits";
        QTest::newRow("servo channel used twice")
            << Mutation([](Json& d) { jointNamed(d, "right_hip")["servo_channel"] = 1; })
            << "joints[3].servo_channel: 1 is already used by left_knee";
        QTest::newRow("servo channel not whole")
            << Mutation([](Json& d) { d["joints"][2]["servo_channel"] = 2.5; })
            << "joints[2].servo_channel: expected a whole number, got 2.5";
        QTest::newRow("unknown top-level key")
            << Mutation([](Json& d) { d["colour"] = "blue"; }) << "unknown key 'colour'";
        QTest::newRow("unknown key in a link")
            << Mutation([](Json& d) { d["links"][2]["colour"] = "blue"; })
            << "links[2]: unknown key 'colour'";
        QTest::newRow("missing key") << Mutation([](Json& d) { d["feet"].erase("width_m"); })
                                     << "feet: missing key 'width_m'";
        QTest::newRow("missing section")
            << Mutation([](Json& d) { d.erase("sensing"); }) << "missing key 'sensing'";
        QTest::newRow("number as string")
            << Mutation([](Json& d) { d["links"][0]["mass_kg"] = "1.0"; })
            << "links[0].mass_kg: expected a number, got the string \"1.0\"";
        QTest::newRow("negative mass") << Mutation([](Json& d) { d["links"][1]["mass_kg"] = -0.5; })
                                       << "links[1].mass_kg: -0.5 is out of range";
        QTest::newRow("zero length") << Mutation([](Json& d) { d["links"][3]["length_m"] = 0; })
                                     << "links[3].length_m: must be greater than 0";
        QTest::newRow("millimetres for metres")
            << Mutation([](Json& d) { d["links"][2]["length_m"] = 100; })
            << "links[2].length_m: 100 is out of range [0, 5]";
        QTest::newRow("com with two components") << Mutation([](Json& d) {
            d["links"][0]["com_m"] = {0.0, 0.1};
        }) << "links[0].com_m: expected 3 elements, got 2";
        QTest::newRow("unknown link") << Mutation([](Json& d) { d["links"][4]["name"] = "tail"; })
                                      << "links[4].name: unknown name 'tail'";
        QTest::newRow("link given twice")
            << Mutation([](Json& d) { d["links"][5]["name"] = "torso"; })
            << "links[5].name: 'torso' given twice";
        QTest::newRow("six joints") << Mutation([](Json& d) { d["joints"].erase(6); })
                                    << "joints: expected 7 elements, got 6";
        QTest::newRow("sensor beyond the toe") << Mutation([](Json& d) {
            d["sensors"][1]["position_m"] = {0.06, 0.02};
        }) << "sensors[1].position_m: x = 0.06 m lies beyond the foot";
        QTest::newRow("sensor beyond the side") << Mutation([](Json& d) {
            d["sensors"][5]["position_m"] = {0.04, 0.031};
        }) << "sensors[5].position_m: y = 0.031 m lies beyond the foot";
        QTest::newRow("offset beyond the ADC")
            << Mutation([](Json& d) { d["sensors"][7]["calibration"]["offset_counts"] = 1024; })
            << "sensors[7].calibration.offset_counts: 1024 is out of range [0, 1023]";
        QTest::newRow("zero gain")
            << Mutation([](Json& d) { d["sensors"][0]["calibration"]["gain_n_per_count"] = 0; })
            << "sensors[0].calibration.gain_n_per_count: must be greater than 0";
        QTest::newRow("filter order too high")
            << Mutation([](Json& d) { d["sensing"]["filter"]["order"] = 9; })
            << "sensing.filter.order: 9 is out of range [1, 8]";
        QTest::newRow("ankle below the sole")
            << Mutation([](Json& d) { d["feet"]["ankle_height_m"] = 0.004; })
            << "feet.ankle_height_m: the ankle axis must lie above the sole";
        QTest::newRow("ankle beyond the heel")
            << Mutation([](Json& d) { d["feet"]["ankle_x_m"] = -0.06; })
            << "feet.ankle_x_m: the ankle must lie above the left foot";
        QTest::newRow("split share over 1")
            << Mutation([](Json& d) { d["control_split"]["torso_share"] = 50; })
            << "control_split.torso_share: 50 is out of range [0, 1]";
        QTest::newRow("another schema")
            << Mutation([](Json& d) { d["schema"] = "mjcf"; })
            << "schema: expected \"zmp-robot-description\", got \"mjcf\"";
        QTest::newRow("future version")
            << Mutation([](Json& d) { d["version"] = 2; })
            << "version: version 2 is not supported (this build reads 1)";
        QTest::newRow("future version with new keys") << Mutation([](Json& d) {
            d["version"] = 3;
            d["actuators"] = Json::array();
        }) << "version: version 3 is not supported";
        QTest::newRow("not an object")
            << Mutation([](Json& d) { d = Json::array(); }) << "expected an object, got an array";
    }

    void badFilesAreRefusedWithTheirPath() {
        QFETCH(Mutation, mutate);
        QFETCH(QString, expected);
        Json doc = paperJson();
        mutate(doc);
        const std::string problem = refusal(doc.dump(2));
        QVERIFY2(QString::fromStdString(problem).startsWith(expected),
                 ("got: " + (problem.empty() ? std::string("accepted") : problem)).c_str());
    }

    void syntaxErrorNamesLineAndColumn() {
        const std::string problem = refusal("{\n  \"schema\": \"zmp-robot-description\",\n"
                                            "  \"version\": ,\n}\n");
        QVERIFY2(problem.find("not valid JSON (line 3, column 14)") != std::string::npos,
                 problem.c_str());
        QVERIFY2(refusal("").find("not valid JSON") != std::string::npos, refusal("").c_str());
    }

    void errorCarriesPathAndProblemApart() {
        Json doc = paperJson();
        doc["joints"][3]["limits_rad"]["min"] = 2.0;
        try {
            parseRobotDescription(doc.dump());
            QFAIL("accepted");
        } catch (const DescriptionError& e) {
            QCOMPARE(QString::fromStdString(e.jsonPath()), QStringLiteral("joints[3].limits_rad"));
            QCOMPARE(QString::fromStdString(e.problem()), QStringLiteral("min > max"));
        }
    }

    void unreadableFilesAreFileErrors() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::string missing = dir.filePath(QStringLiteral("none.json")).toStdString();
        QVERIFY_THROWS_EXCEPTION(DescriptionFileError, loadRobotDescription(missing));
        QVERIFY_THROWS_EXCEPTION(DescriptionFileError,
                                 loadRobotDescription(dir.path().toStdString()));

        const std::string broken = dir.filePath(QStringLiteral("broken.json")).toStdString();
        std::ofstream(broken) << "{ \"schema\": ";
        QVERIFY_THROWS_EXCEPTION(DescriptionError, loadRobotDescription(broken));
    }
};

QTEST_APPLESS_MAIN(TestRobotDescription)
#include "tst_RobotDescription.moc"
