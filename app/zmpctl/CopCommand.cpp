// zmpctl cop: forces and centres of pressure (section V) from the 8 raw force-sensor readings of a
// CSV table on standard input.
#include "CliOptions.h"
#include "Command.h"
#include "NumericCsv.h"

#include "robot/CenterOfPressure.h"
#include "robot/DescriptionLoader.h"

#include <array>
#include <cstdio>
#include <vector>

namespace zmp::cli {

namespace {

robot::RobotDescription robotFrom(const CliParser& parser) {
    if (!parser.isSet(QStringLiteral("robot"))) {
        return robot::paperRobot();
    }
    const QString path = parser.value(QStringLiteral("robot"));
    try {
        return robot::loadRobotDescription(path.toStdString());
    } catch (const robot::DescriptionFileError& e) {
        throw IoFailure(e.what());
    } catch (const robot::DescriptionError& e) {
        throw UsageError(
            QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what())).toStdString());
    }
}

} // namespace

int runCop(const QStringList& arguments) {
    CliParser parser(
        QStringLiteral("cop"),
        QStringLiteral("Per row of a CSV table on standard input with the 8 raw force-sensor "
                       "columns l0..l3, r0..r3 (ADC counts): each foot's force and CoP in its "
                       "sole frame, and the CoP of both feet in the support foot's sole frame. "
                       "Other columns (t_s, ...) are copied first."));
    parser.addOption({QStringLiteral("robot"),
                      QStringLiteral("Robot description (default: the paper's robot)."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("step"),
                      QStringLiteral("How far the right foot stands ahead of the left (m, "
                                     "default 0); the feet are hip_spacing_m apart sideways."),
                      QStringLiteral("M")});
    parser.addOption({QStringLiteral("support"),
                      QStringLiteral("Frame of the CoP of both feet: left, right, or loaded (the "
                                     "foot carrying more force; default)."),
                      QStringLiteral("FOOT")});
    if (!parser.parse(arguments)) {
        return Ok;
    }
    const double step = parser.number(QStringLiteral("step"), 0.0, -2.0, 2.0);
    const QString support =
        parser.choice(QStringLiteral("support"), QStringLiteral("loaded"),
                      {QStringLiteral("left"), QStringLiteral("right"), QStringLiteral("loaded")});
    const robot::RobotDescription description = robotFrom(parser);
    const robot::ForceCalibration calibration(description);
    const robot::CenterOfPressure cop(description);
    const Eigen::Vector2d rightFromLeft = cop.sideBySide() + Eigen::Vector2d(step, 0.0);

    LineInput in;
    NumericCsvReader reader(in);
    std::array<std::size_t, robot::kSensorCount> sensorColumn{};
    std::vector<bool> isSensor(static_cast<std::size_t>(reader.header().size()), false);
    for (std::size_t s = 0; s < robot::kSensorCount; ++s) {
        const QString name = QString::fromUtf8(robot::sensorName(s).data(),
                                               static_cast<qsizetype>(robot::sensorName(s).size()));
        const qsizetype c = reader.column(name);
        if (c < 0) {
            throw reader.errorHere(QStringLiteral("the header needs the columns l0..l3 and r0..r3; "
                                                  "'%1' is missing")
                                       .arg(name));
        }
        sensorColumn[s] = static_cast<std::size_t>(c);
        isSensor[static_cast<std::size_t>(c)] = true;
    }

    CsvWriter out(stdout);
    QStringList header;
    for (qsizetype c = 0; c < reader.header().size(); ++c) {
        if (!isSensor[static_cast<std::size_t>(c)]) {
            header << reader.header().at(c);
        }
    }
    header << QStringLiteral("f_left_n") << QStringLiteral("f_right_n")
           << QStringLiteral("x_cop_left_m") << QStringLiteral("y_cop_left_m")
           << QStringLiteral("x_cop_right_m") << QStringLiteral("y_cop_right_m")
           << QStringLiteral("x_cop_m") << QStringLiteral("y_cop_m")
           << QStringLiteral("support_foot") << QStringLiteral("lifted");
    out.header(header);

    std::vector<double> row;
    robot::SensorValues counts{};
    robot::SensorValues forces{};
    robot::CopReading reading;
    while (reader.next(row)) {
        for (std::size_t s = 0; s < robot::kSensorCount; ++s) {
            counts[s] = row[sensorColumn[s]];
            if (counts[s] < 0 || counts[s] > calibration.maxCounts()) {
                throw reader.errorHere(
                    QStringLiteral("%1 = %2 is outside the %3-bit ADC's range "
                                   "[0, %4]")
                        .arg(QLatin1String(robot::sensorName(s).data(),
                                           static_cast<qsizetype>(robot::sensorName(s).size())))
                        .arg(counts[s])
                        .arg(description.sensing.adcBits)
                        .arg(calibration.maxCounts()));
            }
        }
        calibration.toNewtons(counts, forces);
        if (support == QLatin1String("loaded")) {
            cop.estimate(forces, rightFromLeft, reading);
        } else {
            cop.estimate(forces, rightFromLeft,
                         support == QLatin1String("left") ? robot::Side::Left : robot::Side::Right,
                         reading);
        }
        for (std::size_t c = 0; c < row.size(); ++c) {
            if (!isSensor[c]) {
                out.number(row[c]);
            }
        }
        for (const auto& foot : reading.feet) {
            out.number(foot.forceN);
        }
        for (const auto& foot : reading.feet) {
            out.number(foot.copM.x());
            out.number(foot.copM.y());
        }
        out.number(reading.copM.x());
        out.number(reading.copM.y());
        out.text(reading.supportFoot == robot::Side::Left ? "left" : "right");
        out.number(reading.lifted ? 1 : 0);
        out.endRow();
    }
    out.finish();
    return Ok;
}

} // namespace zmp::cli
