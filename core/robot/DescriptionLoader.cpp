#include "robot/DescriptionLoader.h"

#include "robot/JsonCursor.h"

#include "control/Errors.h"
#include "control/TextFile.h"
#include "control/TextInput.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

namespace zmp::robot {

namespace {

constexpr std::string_view kSchemaName = "zmp-robot-description";
constexpr double kDegToRad = std::numbers::pi / 180.0;
// Generous bounds that catch unit slips (millimetres for metres, grams for kilograms) without
// constraining a real robot of this kind.
constexpr double kMaxLengthM = 5.0;
constexpr double kMaxMassKg = 100.0;
constexpr int kMaxServoChannel = 31;
constexpr int kMaxFilterOrder = 8;

Eigen::Vector3d vector3(const JsonCursor& c, bool positive) {
    c.expectArray(3);
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i) {
        v[static_cast<Eigen::Index>(i)] =
            positive ? c[i].positive(kMaxLengthM) : c[i].number(-kMaxLengthM, kMaxLengthM);
    }
    return v;
}

/// Reads an array of named entries, each name from `lookup` exactly once, in any order.
template <std::size_t N, typename Lookup, typename ReadOne>
void readNamed(const JsonCursor& array, Lookup lookup, ReadOne readOne) {
    array.expectArray(N);
    std::array<std::optional<std::string>, N> seen{};
    for (std::size_t i = 0; i < N; ++i) {
        const JsonCursor entry = array[i];
        const JsonCursor nameField = entry["name"];
        const std::string n = nameField.string();
        const auto id = lookup(n);
        if (!id) {
            nameField.fail("unknown name '" + control::printable(n) + "'");
        }
        auto& slot = seen[static_cast<std::size_t>(*id)];
        if (slot) {
            nameField.fail("'" + control::printable(n) + "' given twice");
        }
        slot = n;
        readOne(entry, *id);
    }
}

Link readLink(const JsonCursor& c) {
    c.expectObject({"name", "mass_kg", "length_m", "com_m", "size_m"});
    Link l;
    l.massKg = c["mass_kg"].positive(kMaxMassKg);
    l.lengthM = c["length_m"].positive(kMaxLengthM);
    l.comM = vector3(c["com_m"], false);
    l.sizeM = vector3(c["size_m"], true);
    return l;
}

Joint readJoint(const JsonCursor& c) {
    c.expectObject(
        {"name", "servo_channel", "limits_rad", "max_speed_rad_s", "max_torque_n_m", "home_rad"});
    Joint j;
    j.servoChannel = static_cast<int>(c["servo_channel"].integer(0, kMaxServoChannel));
    const JsonCursor limits = c["limits_rad"];
    limits.expectObject({"min", "max"});
    j.limits.minRad = limits["min"].number(-std::numbers::pi, std::numbers::pi);
    j.limits.maxRad = limits["max"].number(-std::numbers::pi, std::numbers::pi);
    if (j.limits.minRad > j.limits.maxRad) {
        limits.fail("min > max");
    }
    if (j.limits.minRad == j.limits.maxRad) {
        limits.fail("min = max: the joint could not move");
    }
    j.maxSpeedRadS = c["max_speed_rad_s"].positive(1000.0);
    j.maxTorqueNm = c["max_torque_n_m"].positive(1000.0);
    const JsonCursor home = c["home_rad"];
    j.homeRad = home.number(-std::numbers::pi, std::numbers::pi);
    if (j.homeRad < j.limits.minRad || j.homeRad > j.limits.maxRad) {
        home.fail(formatNumber(j.homeRad) + " is outside the joint's limits [" +
                  formatNumber(j.limits.minRad) + ", " + formatNumber(j.limits.maxRad) + "]");
    }
    return j;
}

Feet readFeet(const JsonCursor& c) {
    c.expectObject({"width_m", "sole_thickness_m", "ankle_height_m", "ankle_x_m", "pad_radius_m"});
    Feet f;
    f.widthM = c["width_m"].positive(kMaxLengthM);
    f.soleThicknessM = c["sole_thickness_m"].positive(kMaxLengthM);
    const JsonCursor ankleHeight = c["ankle_height_m"];
    f.ankleHeightM = ankleHeight.positive(kMaxLengthM);
    if (f.ankleHeightM <= f.soleThicknessM) {
        ankleHeight.fail("the ankle axis must lie above the sole (sole_thickness_m = " +
                         formatNumber(f.soleThicknessM) + ")");
    }
    f.ankleXM = c["ankle_x_m"].number(-kMaxLengthM, kMaxLengthM);
    const JsonCursor pad = c["pad_radius_m"];
    f.padRadiusM = pad.positive(kMaxLengthM);
    if (f.padRadiusM >= f.widthM / 2) {
        pad.fail("a pad must be narrower than half the foot (width_m = " + formatNumber(f.widthM) +
                 ")");
    }
    return f;
}

Sensing readSensing(const JsonCursor& c) {
    c.expectObject({"adc_bits", "contact_threshold_n", "filter"});
    Sensing s;
    s.adcBits = static_cast<int>(c["adc_bits"].integer(1, 24));
    s.contactThresholdN = c["contact_threshold_n"].positive(1.0e4);
    const JsonCursor filter = c["filter"];
    filter.expectObject({"order", "cutoff_hz"});
    s.filterOrder = static_cast<int>(filter["order"].integer(1, kMaxFilterOrder));
    s.filterCutoffHz = filter["cutoff_hz"].positive(1.0e6);
    return s;
}

ForceSensor readSensor(const JsonCursor& c, const Sensing& sensing) {
    c.expectObject({"name", "position_m", "calibration"});
    ForceSensor s;
    const JsonCursor position = c["position_m"];
    position.expectArray(2);
    s.positionM = {position[0].number(-kMaxLengthM, kMaxLengthM),
                   position[1].number(-kMaxLengthM, kMaxLengthM)};
    const JsonCursor calibration = c["calibration"];
    calibration.expectObject({"offset_counts", "gain_n_per_count"});
    s.calibration.offsetCounts =
        calibration["offset_counts"].number(0.0, static_cast<double>(sensing.maxCounts()));
    s.calibration.gainNPerCount = calibration["gain_n_per_count"].positive(1.0e4);
    return s;
}

/// A sensor must lie under its foot, or the CoP could leave the sole.
void checkSensorUnderFoot(const JsonCursor& position, const ForceSensor& s, double footLengthM,
                          double footWidthM) {
    if (std::abs(s.positionM.x()) > footLengthM / 2) {
        position.fail("x = " + formatNumber(s.positionM.x()) +
                      " m lies beyond the foot (half its length is " +
                      formatNumber(footLengthM / 2) + " m)");
    }
    if (std::abs(s.positionM.y()) > footWidthM / 2) {
        position.fail("y = " + formatNumber(s.positionM.y()) +
                      " m lies beyond the foot (half its width is " + formatNumber(footWidthM / 2) +
                      " m)");
    }
}

Normalisation readNormalisation(const JsonCursor& c) {
    c.expectObject({"torso_deg", "ankle_deg", "lateral_deg", "x_zmp_m"});
    Normalisation n;
    n.torsoRad = c["torso_deg"].positive(180.0) * kDegToRad;
    n.ankleRad = c["ankle_deg"].positive(180.0) * kDegToRad;
    n.lateralRad = c["lateral_deg"].positive(180.0) * kDegToRad;
    n.xZmpM = c["x_zmp_m"].positive(kMaxLengthM);
    return n;
}

ControlSplit readControlSplit(const JsonCursor& c) {
    c.expectObject({"torso_share", "ankle_share", "ankle_divisor"});
    ControlSplit s;
    s.torsoShare = c["torso_share"].number(0.0, 1.0);
    s.ankleShare = c["ankle_share"].number(0.0, 1.0);
    s.ankleDivisor = c["ankle_divisor"].positive(1.0e3);
    return s;
}

std::string lineAndColumn(std::string_view text, std::size_t byte) {
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

RobotDescription read(const JsonCursor& root) {
    // Schema and version first: a file of another kind or version gets that message and not a
    // confusing one about the keys it has.
    root.expectObject({"*"});
    const JsonCursor schema = root["schema"];
    if (schema.string() != kSchemaName) {
        schema.fail("expected \"" + std::string(kSchemaName) + "\", got \"" + schema.string() +
                    "\"");
    }
    const JsonCursor version = root["version"];
    const long long v = version.integer(0, 1'000'000);
    if (v != RobotDescription::kSchemaVersion) {
        version.fail("version " + std::to_string(v) + " is not supported (this build reads " +
                     std::to_string(RobotDescription::kSchemaVersion) + ")");
    }
    root.expectObject({"schema", "version", "name", "gravity_m_s2", "hip_spacing_m", "links",
                       "joints", "feet", "sensors", "sensing", "normalisation", "control_split"});

    RobotDescription d;
    const JsonCursor nameField = root["name"];
    d.name = nameField.string();
    if (d.name.empty()) {
        nameField.fail("must not be empty");
    }
    d.gravityMS2 = root["gravity_m_s2"].positive(100.0);
    d.hipSpacingM = root["hip_spacing_m"].positive(kMaxLengthM);

    readNamed<kLinkCount>(root["links"], linkFromName, [&](const JsonCursor& c, LinkId id) {
        d.links[index(id)] = readLink(c);
    });

    // Servo channels are unique: the second user of a channel is refused.
    std::array<std::optional<JointId>, kMaxServoChannel + 1> channelOwner{};
    readNamed<kJointCount>(root["joints"], jointFromName, [&](const JsonCursor& c, JointId id) {
        const Joint j = readJoint(c);
        auto& owner = channelOwner[static_cast<std::size_t>(j.servoChannel)];
        if (owner) {
            c["servo_channel"].fail(std::to_string(j.servoChannel) + " is already used by " +
                                    std::string(name(*owner)));
        }
        owner = id;
        d.joints[index(id)] = j;
    });

    d.feet = readFeet(root["feet"]);
    const JsonCursor ankleX = root["feet"]["ankle_x_m"];
    for (const Side side : {Side::Left, Side::Right}) {
        if (std::abs(d.feet.ankleXM) >= d.link(leg(side).foot).lengthM / 2) {
            ankleX.fail("the ankle must lie above the " + std::string(name(side)) + " foot");
        }
    }

    d.sensing = readSensing(root["sensing"]);
    readNamed<kSensorCount>(
        root["sensors"], sensorFromName, [&](const JsonCursor& c, std::size_t sensor) {
            d.sensors[sensor] = readSensor(c, d.sensing);
            checkSensorUnderFoot(c["position_m"], d.sensors[sensor],
                                 d.link(leg(sensorSide(sensor)).foot).lengthM, d.feet.widthM);
        });

    d.normalisation = readNormalisation(root["normalisation"]);
    d.controlSplit = readControlSplit(root["control_split"]);
    return d;
}

} // namespace

RobotDescription parseRobotDescription(std::string_view json) {
    nlohmann::json document;
    try {
        document = nlohmann::json::parse(json.begin(), json.end());
    } catch (const nlohmann::json::parse_error& e) {
        // nlohmann's message repeats the byte offset in its own words; give line and column.
        std::string what = e.what();
        const auto pos = what.find("syntax error");
        throw DescriptionError(
            "", "not valid JSON (" + lineAndColumn(json, e.byte == 0 ? 0 : e.byte - 1) +
                    "): " + (pos == std::string::npos ? what : what.substr(pos)));
    } catch (const nlohmann::json::out_of_range& e) {
        // A number beyond a double (1e400): the lexer names the literal, not where it stands.
        const std::string what = e.what();
        const auto quote = what.find('\'');
        const std::string literal = quote == std::string::npos
                                        ? std::string()
                                        : what.substr(quote + 1, what.rfind('\'') - quote - 1);
        const auto at = literal.empty() ? std::string_view::npos : json.find(literal);
        throw DescriptionError("", "not valid JSON (" +
                                       (at == std::string_view::npos ? std::string("somewhere")
                                                                     : lineAndColumn(json, at)) +
                                       "): the number " + control::printable(literal) +
                                       " is beyond the range of a double");
    } catch (const nlohmann::json::exception& e) {
        throw DescriptionError("", std::string("not valid JSON: ") + e.what());
    }
    return read(JsonCursor(document, ""));
}

RobotDescription loadRobotDescription(const std::filesystem::path& file) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
        throw DescriptionFileError("cannot read robot description '" + file.string() +
                                   "': it is a directory");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw DescriptionFileError("cannot open robot description '" + file.string() +
                                   "': " + std::strerror(errno));
    }
    std::string text;
    try {
        text = control::readBounded(in, "robot description '" + file.string() + "'");
    } catch (const control::InputError& e) {
        throw DescriptionError("", e.what()); // /dev/zero: bad input, not a read failure
    } catch (const control::FileError& e) {
        throw DescriptionFileError(e.what());
    }
    return parseRobotDescription(text);
}

RobotDescription paperRobot() {
    return parseRobotDescription(paperRobotJson());
}

} // namespace zmp::robot
