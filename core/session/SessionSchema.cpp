#include "session/SessionSchema.h"

#include <array>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace zmp::session {

namespace {

template <auto Member>
using FieldType = std::remove_cvref_t<decltype(std::declval<LoopSample&>().*Member)>;

template <auto Member>
SampleColumn realColumn(const char* name, const char* unit, const char* description) {
    SampleColumn c{name, unit, description};
    c.getReal = [](const LoopSample& s) {
        return s.*Member;
    };
    c.setReal = [](LoopSample& s, double v) {
        s.*Member = v;
    };
    return c;
}

template <auto Member, std::size_t Index>
SampleColumn arrayColumn(const char* name, const char* unit, const char* description) {
    SampleColumn c{name, unit, description};
    c.getReal = [](const LoopSample& s) {
        return (s.*Member)[Index];
    };
    c.setReal = [](LoopSample& s, double v) {
        (s.*Member)[Index] = v;
    };
    return c;
}

template <auto Member>
SampleColumn integerColumn(const char* name, const char* unit, const char* description,
                           std::int64_t min, std::int64_t max) {
    SampleColumn c{name, unit, description, true, min, max};
    c.getInteger = [](const LoopSample& s) {
        return static_cast<std::int64_t>(s.*Member);
    };
    c.setInteger = [](LoopSample& s, std::int64_t v) {
        s.*Member = static_cast<FieldType<Member>>(v);
    };
    return c;
}

template <auto Member, std::size_t Index>
SampleColumn countArrayColumn(const char* name, const char* description, int sinceVersion) {
    using T = typename FieldType<Member>::value_type;
    SampleColumn c{
        name, "", description, true, std::numeric_limits<T>::min(), std::numeric_limits<T>::max()};
    c.getInteger = [](const LoopSample& s) {
        return static_cast<std::int64_t>((s.*Member)[Index]);
    };
    c.setInteger = [](LoopSample& s, std::int64_t v) {
        (s.*Member)[Index] = static_cast<T>(v);
    };
    c.sinceVersion = sinceVersion;
    return c;
}

template <std::size_t Index> SampleColumn forceCount(const char* name, const char* description) {
    return countArrayColumn<&LoopSample::forceCounts, Index>(name, description, 2);
}

// An integer field over its type's whole range (capped to SQLite's signed 64 bits).
template <auto Member>
SampleColumn countColumn(const char* name, const char* unit, const char* description) {
    using T = FieldType<Member>;
    constexpr auto top = std::numeric_limits<T>::max();
    constexpr std::int64_t max =
        static_cast<std::uint64_t>(top) >
                static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())
            ? std::numeric_limits<std::int64_t>::max()
            : static_cast<std::int64_t>(top);
    return integerColumn<Member>(name, unit, description,
                                 static_cast<std::int64_t>(std::numeric_limits<T>::min()), max);
}

// An enumeration stored as its number, 0..last.
template <auto Member>
SampleColumn codeColumn(const char* name, const char* description, FieldType<Member> last) {
    return integerColumn<Member>(name, "", description, 0, static_cast<std::int64_t>(last));
}

SampleColumn since(SampleColumn c, int version) {
    c.sinceVersion = version;
    return c;
}

std::vector<SampleColumn> makeSampleColumns() {
    using S = LoopSample;
    return {
        countColumn<&S::period>("period", "", "the loop's period counter since it started"),
        countColumn<&S::sensorSequence>("sensor_sequence", "",
                                        "the sensor frame's sequence number"),
        countColumn<&S::parameterVersion>("parameter_version", "", "the parameter set in force"),
        realColumn<&S::robotTime_s>("robot_time_s", "s", "the robot's clock, from the frame"),
        realColumn<&S::gaitTime_s>("gait_time_s", "s", "time since walking started"),
        countColumn<&S::arrival_ns>("arrival_ns", "ns", "monotonic time the frame arrived"),
        realColumn<&S::latency_s>("latency_s", "s", "frame arrival to command written"),
        codeColumn<&S::state>("state",
                              "loop state: 0 disconnected, 1 connected, 2 standing, "
                              "3 walking, 4 stopping, 5 holding",
                              LoopState::Holding),
        countColumn<&S::step>("step", "", "the gait's step k"),
        codeColumn<&S::phase>("phase", "support phase: 0 single, 1 double", SupportPhase::Double),
        codeColumn<&S::supportFoot>("support_foot", "support foot: 0 left, 1 right", Foot::Right),
        countColumn<&S::robotStatus>("robot_status", "", "the sensor frame's status bits"),
        forceCount<0>("force_count_l0", "left foot sensor 0, raw ADC counts as received"),
        forceCount<1>("force_count_l1", "left foot sensor 1, raw ADC counts as received"),
        forceCount<2>("force_count_l2", "left foot sensor 2, raw ADC counts as received"),
        forceCount<3>("force_count_l3", "left foot sensor 3, raw ADC counts as received"),
        forceCount<4>("force_count_r0", "right foot sensor 0, raw ADC counts as received"),
        forceCount<5>("force_count_r1", "right foot sensor 1, raw ADC counts as received"),
        forceCount<6>("force_count_r2", "right foot sensor 2, raw ADC counts as received"),
        forceCount<7>("force_count_r3", "right foot sensor 3, raw ADC counts as received"),
        since(integerColumn<&S::servoReported>(
                  "servo_reported", "",
                  "1: the frame carried servo positions (measured_* are them as received); "
                  "0: it did not (measured_* are the command)",
                  0, 1),
              2),
        arrayColumn<&S::force_N, 0>("force_l0_N", "N", "left foot sensor 0, filtered"),
        arrayColumn<&S::force_N, 1>("force_l1_N", "N", "left foot sensor 1, filtered"),
        arrayColumn<&S::force_N, 2>("force_l2_N", "N", "left foot sensor 2, filtered"),
        arrayColumn<&S::force_N, 3>("force_l3_N", "N", "left foot sensor 3, filtered"),
        arrayColumn<&S::force_N, 4>("force_r0_N", "N", "right foot sensor 0, filtered"),
        arrayColumn<&S::force_N, 5>("force_r1_N", "N", "right foot sensor 1, filtered"),
        arrayColumn<&S::force_N, 6>("force_r2_N", "N", "right foot sensor 2, filtered"),
        arrayColumn<&S::force_N, 7>("force_r3_N", "N", "right foot sensor 3, filtered"),
        realColumn<&S::forceLeft_N>("force_left_N", "N", "left foot total"),
        realColumn<&S::forceRight_N>("force_right_N", "N", "right foot total"),
        realColumn<&S::xZmp_m>("x_zmp_m", "m", "measured X_ZMP, support foot's frame"),
        realColumn<&S::xZmpRef_m>("x_zmp_ref_m", "m", "X_ZMP reference, support foot's frame"),
        realColumn<&S::xComRef_m>("x_com_ref_m", "m", "X_CoM reference, support foot's frame"),
        realColumn<&S::error_m>("error_m", "m", "e = X_ZMP - X_ZMP_ref"),
        realColumn<&S::deltaError_m>("delta_error_m", "m", "e's change over the period"),
        since(realColumn<&S::comError_m>("com_error_m", "m",
                                         "x_com - x_com_ref: measured CoM (eq. 1) - reference"),
              kComErrorSchemaVersion),
        since(realColumn<&S::deltaComError_m>("delta_com_error_m", "m",
                                              "its change over the period, low-passed (45 ms)"),
              kComErrorSchemaVersion),
        realColumn<&S::correction_rad>("correction_rad", "rad", "controller output"),
        realColumn<&S::torsoCorrection_rad>("torso_correction_rad", "rad", "share at the hips"),
        realColumn<&S::ankleCorrection_rad>("ankle_correction_rad", "rad", "share at the ankles"),
        realColumn<&S::thetaTorso_rad>("theta_torso_rad", "rad", "torso pitch"),
        realColumn<&S::thetaAnkle_rad>("theta_ankle_rad", "rad", "support ankle angle"),
        realColumn<&S::thetaLateral_rad>("theta_lateral_rad", "rad", "lateral pendulum angle"),
        arrayColumn<&S::jointCommand_rad, 0>("command_hip_left_rad", "rad", "sent: left hip"),
        arrayColumn<&S::jointCommand_rad, 1>("command_knee_left_rad", "rad", "sent: left knee"),
        arrayColumn<&S::jointCommand_rad, 2>("command_ankle_left_rad", "rad", "sent: left ankle"),
        arrayColumn<&S::jointCommand_rad, 3>("command_hip_right_rad", "rad", "sent: right hip"),
        arrayColumn<&S::jointCommand_rad, 4>("command_knee_right_rad", "rad", "sent: right knee"),
        arrayColumn<&S::jointCommand_rad, 5>("command_ankle_right_rad", "rad", "sent: right ankle"),
        arrayColumn<&S::jointCommand_rad, 6>("command_lateral_rad", "rad", "sent: pendulum"),
        arrayColumn<&S::jointMeasured_rad, 0>("measured_hip_left_rad", "rad", "servo: left hip"),
        arrayColumn<&S::jointMeasured_rad, 1>("measured_knee_left_rad", "rad", "servo: left knee"),
        arrayColumn<&S::jointMeasured_rad, 2>("measured_ankle_left_rad", "rad",
                                              "servo: left ankle"),
        arrayColumn<&S::jointMeasured_rad, 3>("measured_hip_right_rad", "rad", "servo: right hip"),
        arrayColumn<&S::jointMeasured_rad, 4>("measured_knee_right_rad", "rad",
                                              "servo: right knee"),
        arrayColumn<&S::jointMeasured_rad, 5>("measured_ankle_right_rad", "rad",
                                              "servo: right ankle"),
        arrayColumn<&S::jointMeasured_rad, 6>("measured_lateral_rad", "rad", "servo: pendulum"),
    };
}

std::vector<TableShape> makeTables(int version) {
    TableShape metadata{"metadata",
                        {{"key", "TEXT", "PRIMARY KEY NOT NULL"}, {"value", "TEXT", "NOT NULL"}}};
    TableShape samples{"samples", {{"seq", "INTEGER", "PRIMARY KEY"}}};
    for (const SampleColumn& c : sampleColumns(version)) {
        samples.columns.push_back(
            {c.name, c.integer ? "INTEGER" : "REAL", c.integer ? "NOT NULL" : ""});
    }
    TableShape events{"events",
                      {{"seq", "INTEGER", "PRIMARY KEY"},
                       {"time_ns", "INTEGER", "NOT NULL"},
                       {"period", "INTEGER", "NOT NULL"},
                       {"kind", "INTEGER", "NOT NULL"},
                       {"text", "TEXT", "NOT NULL"}}};
    if (version < 2) {
        return {metadata, samples, events};
    }
    // The parameter values in force in the loop from a period on, each time they changed, with
    // the version in force (the samples' parameter_version), as JSON name: value. A version's
    // immediate changes apply before its step-boundary ones: one version may have two rows.
    TableShape parameterSets{"parameter_sets",
                             {{"seq", "INTEGER", "PRIMARY KEY"},
                              {"period", "INTEGER", "NOT NULL"},
                              {"time_ns", "INTEGER", "NOT NULL"},
                              {"version", "INTEGER", "NOT NULL"},
                              {"parameters", "TEXT", "NOT NULL"}}};
    // The operator's text at a session time, added while or after recording.
    TableShape markers{"markers",
                       {{"seq", "INTEGER", "PRIMARY KEY"},
                        {"time_s", "REAL", "NOT NULL"},
                        {"text", "TEXT", "NOT NULL"},
                        {"added_utc", "TEXT", "NOT NULL"}}};
    return {metadata, samples, events, parameterSets, markers};
}

} // namespace

std::span<const SampleColumn> sampleColumns() {
    static const std::vector<SampleColumn> columns = makeSampleColumns();
    return columns;
}

std::span<const SampleColumn> sampleColumns(int version) {
    static const auto byVersion = [] {
        std::array<std::vector<SampleColumn>, kSchemaVersion + 1> columns;
        for (int v = kOldestSchemaVersion; v <= kSchemaVersion; ++v) {
            for (const SampleColumn& c : sampleColumns()) {
                if (c.sinceVersion <= v) {
                    columns[static_cast<std::size_t>(v)].push_back(c);
                }
            }
        }
        return columns;
    }();
    if (version < kOldestSchemaVersion || version > kSchemaVersion) {
        throw std::logic_error("no session schema " + std::to_string(version));
    }
    return byVersion[static_cast<std::size_t>(version)];
}

std::span<const TableShape> sessionTables() {
    static const std::vector<TableShape> tables = makeTables(kSchemaVersion);
    return tables;
}

std::span<const TableShape> sessionTables(int version) {
    static const auto byVersion = [] {
        std::array<std::vector<TableShape>, kSchemaVersion + 1> tables;
        for (int v = kOldestSchemaVersion; v <= kSchemaVersion; ++v) {
            tables[static_cast<std::size_t>(v)] = makeTables(v);
        }
        return tables;
    }();
    if (version < kOldestSchemaVersion || version > kSchemaVersion) {
        throw std::logic_error("no session schema " + std::to_string(version));
    }
    return byVersion[static_cast<std::size_t>(version)];
}

const TableShape& sessionTable(const std::string& name, int version) {
    for (const TableShape& t : sessionTables(version)) {
        if (t.name == name) {
            return t;
        }
    }
    throw std::logic_error("no session table named " + name + " in schema " +
                           std::to_string(version));
}

const TableShape& sessionTable(const std::string& name) {
    for (const TableShape& t : sessionTables()) {
        if (t.name == name) {
            return t;
        }
    }
    throw std::logic_error("no session table named " + name);
}

std::string schemaSql() {
    std::string sql;
    for (const TableShape& t : sessionTables()) {
        sql += "CREATE TABLE " + t.name + " (";
        for (std::size_t i = 0; i < t.columns.size(); ++i) {
            const ColumnShape& c = t.columns[i];
            sql += (i ? ", " : "") + c.name + " " + c.type;
            if (!c.constraints.empty()) {
                sql += " " + c.constraints;
            }
        }
        // STRICT: SQLite itself refuses a value of the wrong type (SQLite >= 3.37).
        sql += ") STRICT;\n";
    }
    // Range reads by period and by time (docs/session-format.md).
    sql += "CREATE INDEX samples_period ON samples(period);\n"
           "CREATE INDEX samples_arrival ON samples(arrival_ns);\n";
    return sql;
}

std::string placeholders(std::size_t n) {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) {
        s += i ? ", ?" : "?";
    }
    return s;
}

std::string columnList(const TableShape& table, bool withKey) {
    std::string s;
    for (std::size_t i = withKey ? 0 : 1; i < table.columns.size(); ++i) {
        if (!s.empty()) {
            s += ", ";
        }
        s += table.columns[i].name;
    }
    return s;
}

} // namespace zmp::session
