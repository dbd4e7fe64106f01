#include "session/TeacherSamples.h"

#include "control/Errors.h"
#include "control/Sha256.h"
#include "session/PerformanceIndexes.h"
#include "session/SessionReader.h"
#include "session/SessionSchema.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <set>
#include <string>

namespace zmp::session {

namespace {

// The teachers an SVR learns from (docs/controller.md, "Training from sessions"): the paper's PD
// of the ZMP error, whose rows are (e, Δe), and the CoM-state PD, whose rows are the CoM's error
// and its change (recorded from schema 3 on).
constexpr const char* kPdTeacher = "pd";
constexpr const char* kComTeacher = "com";

// The controller a parameter set's JSON names ("" when it names none).
std::string controllerIn(const std::string& json) {
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
    return o.value(QLatin1String("controller")).toString().toStdString();
}

// The controller a file without parameter sets (schema 1) was recorded with.
std::string recordedController(const SessionMetadata& metadata) {
    const auto parameters = metadata.values.find("parameters");
    if (parameters != metadata.values.end()) {
        if (std::string c = controllerIn(parameters->second); !c.empty()) {
            return c;
        }
    }
    const auto controller = metadata.values.find("controller");
    return controller == metadata.values.end() ? std::string() : controller->second;
}

std::string listed(const std::set<std::string>& names) {
    std::string text;
    for (const std::string& name : names) {
        text += (text.empty() ? "" : ", ") + (name.empty() ? std::string("unknown") : name);
    }
    return text.empty() ? std::string("none") : text;
}

} // namespace

control::ControlSamples teacherSamples(const std::vector<std::filesystem::path>& sessions) {
    std::vector<double> values; // error, its change, correction a row
    control::ControlSamples samples;
    std::string teacher; // the first teacher found: every row must be of it
    for (const std::filesystem::path& path : sessions) {
        SessionReader reader(path.string());
        const std::vector<ParameterSetRecord> sets = reader.parameterSets();
        const std::string fallback = recordedController(reader.metadata());
        std::size_t next = 0; // the first set not yet in force
        std::string controller = sets.empty() ? fallback : std::string();
        std::set<std::string> walkedWith;
        Eigen::Index rows = 0;
        reader.forEachSample(SampleRange::all(), [&](const LoopSample& s) {
            while (next < sets.size() && sets[next].period <= s.period) {
                controller = controllerIn(sets[next++].parameters);
            }
            if (!isWalkingState(s.state)) {
                return;
            }
            walkedWith.insert(controller);
            if (controller != kPdTeacher && controller != kComTeacher) {
                return;
            }
            if (teacher.empty()) {
                teacher = controller;
            } else if (controller != teacher) {
                throw control::InputError(
                    path.string() + ": walks under the " + controller +
                    " teacher where the rows before were of the " + teacher +
                    " teacher; an SVR learns one teacher (their inputs differ): train on each's "
                    "sessions apart");
            }
            if (controller == kComTeacher && reader.schemaVersion() < kComErrorSchemaVersion) {
                throw control::InputError(
                    path.string() + ": a session of schema " +
                    std::to_string(reader.schemaVersion()) +
                    " holds no CoM error per sample, which the com teacher's rows need; record "
                    "the walk again");
            }
            if (static_cast<Eigen::Index>(values.size() / 3) >= kMaxTeacherRows) {
                throw control::InputError(path.string() + ": more than " +
                                          std::to_string(kMaxTeacherRows) +
                                          " rows in all: train on fewer sessions");
            }
            if (controller == kComTeacher) {
                values.insert(values.end(), {s.comError_m, s.deltaComError_m, s.correction_rad});
            } else {
                values.insert(values.end(), {s.error_m, s.deltaError_m, s.correction_rad});
            }
            ++rows;
        });
        if (rows == 0) {
            throw control::InputError(
                path.string() + ": no walk under a teacher (pd or com) to learn from (" +
                (walkedWith.empty() ? std::string("no walking samples")
                                    : "walked with controller " + listed(walkedWith)) +
                "); record one with --controller pd or --controller com");
        }
        samples.files.push_back({path, rows});
    }
    samples.kind =
        teacher == kComTeacher ? control::SvrFeatures::ComError : control::SvrFeatures::ZmpError;
    const auto rows = static_cast<Eigen::Index>(values.size() / 3);
    samples.features.resize(rows, 2);
    samples.targets_rad.resize(rows);
    for (Eigen::Index i = 0; i < rows; ++i) {
        const auto at = static_cast<std::size_t>(i) * 3;
        samples.features(i, 0) = values[at];
        samples.features(i, 1) = values[at + 1];
        samples.targets_rad(i) = values[at + 2];
    }
    samples.source = "sessions";
    samples.sha256 = control::sha256Hex(control::controlSamplesCsv(samples));
    return samples;
}

} // namespace zmp::session
