#include "session/SessionAnnotator.h"

#include "session/SessionReader.h"
#include "session/SessionSchema.h"

#include <QDateTime>

#include <cmath>

namespace zmp::session {

namespace {

// Checked as any session is read; what may be annotated: a closed file of the current schema.
// Returns its duration in session time.
double checkedDuration(const std::string& path) {
    SessionReader reader(path);
    if (!reader.limitations().empty()) {
        throw SessionError(SessionError::Kind::InvalidValue, path + ": " + reader.limitations());
    }
    if (!reader.closed()) {
        throw SessionError(SessionError::Kind::InvalidValue,
                           path + ": the recording did not close (it may still be recording, "
                                  "or it needs its -wal): notes and markers go into closed "
                                  "sessions only");
    }
    const SessionSummary summary = reader.summary();
    if (summary.samples == 0) {
        return 0;
    }
    // Session time runs from the origin (the earliest row) to the last sample's arrival.
    const LoopSample last =
        reader.samples(SampleRange::periods(summary.lastPeriod, summary.lastPeriod)).back();
    return static_cast<double>(last.arrival_ns - reader.timeOrigin_ns()) / 1e9;
}

std::string nowUtc() {
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString();
}

} // namespace

SessionAnnotator::SessionAnnotator(const std::string& path)
    : duration_s_(checkedDuration(path))
    , db_(path, SqliteDatabase::Mode::ReadWrite) {
    db_.exec("PRAGMA busy_timeout=5000");
}

void SessionAnnotator::checkText(const std::string& text, const char* what) const {
    if (text.size() > kMaxTextBytes) {
        throw SessionError(SessionError::Kind::InvalidValue,
                           db_.path() + ": the " + what + " is " + std::to_string(text.size()) +
                               " bytes, more than the " + std::to_string(kMaxTextBytes) +
                               " a session keeps");
    }
    if (text.find('\0') != std::string::npos) {
        throw SessionError(SessionError::Kind::InvalidValue,
                           db_.path() + ": the " + what + " holds a NUL character");
    }
}

void SessionAnnotator::setNote(const std::string& text) {
    checkText(text, "note");
    SqliteTransaction transaction(db_);
    if (text.empty()) {
        SqliteStatement remove = db_.prepare("DELETE FROM metadata WHERE key = ?");
        remove.bind(1, std::string_view(metadata_key::kNote));
        remove.step();
    } else {
        SqliteStatement upsert =
            db_.prepare("INSERT OR REPLACE INTO metadata (key, value) VALUES (?, ?)");
        upsert.bind(1, std::string_view(metadata_key::kNote));
        upsert.bind(2, std::string_view(text));
        upsert.step();
    }
    transaction.commit();
}

void SessionAnnotator::addMarker(double time_s, const std::string& text) {
    checkText(text, "marker's text");
    if (!std::isfinite(time_s) || time_s < 0 || time_s > duration_s_) {
        throw SessionError(SessionError::Kind::InvalidValue,
                           db_.path() + ": a marker at " + std::to_string(time_s) +
                               " s is outside the session (0 to " + std::to_string(duration_s_) +
                               " s)");
    }
    SqliteTransaction transaction(db_);
    SqliteStatement insert =
        db_.prepare("INSERT INTO markers (" + columnList(sessionTable("markers"), false) +
                    ") VALUES (?, ?, ?)");
    insert.bind(1, time_s);
    insert.bind(2, std::string_view(text));
    insert.bind(3, std::string_view(nowUtc()));
    insert.step();
    transaction.commit();
}

} // namespace zmp::session
