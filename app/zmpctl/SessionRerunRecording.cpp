// zmpctl session rerun --record: the re-run written as a session that names its source.
#include "SessionRerunRecording.h"

#include "CliOptions.h"
#include "SessionSubcommands.h"

#include "control/TextFile.h"

#include <QFileInfo>

#include <filesystem>

namespace zmp::cli {

/// The output is never the recording, nor one of SQLite's companions of it.
void refuseRecordOverSource(const QString& out, const QString& source) {
    const std::filesystem::path output = localPath(out);
    const std::filesystem::path recording = localPath(source);
    try {
        control::refuseOutputOnInput(output, {recording});
    } catch (const control::InputError& e) {
        throw UsageError(std::string("--record: ") + e.what() +
                         " (a re-run never writes over its source)");
    }
    std::error_code error;
    const auto named = std::filesystem::weakly_canonical(output, error).string();
    const auto base = std::filesystem::weakly_canonical(recording, error).string();
    if (named == base) {
        throw UsageError("--record: " + output.string() +
                         " is the session being re-run: a re-run never writes over its source");
    }
    for (const char* suffix : {"-wal", "-shm", "-journal"}) {
        if (named == base + suffix) {
            throw UsageError("--record: " + output.string() + " is the recording's " +
                             (suffix + 1) + " file: writing it would destroy the recording");
        }
    }
    if (std::filesystem::exists(output, error)) {
        throw IoFailure("--record: " + output.string() +
                        " exists: a session is never written over");
    }
}

RerunRecording::RerunRecording(const std::string& path, const session::SessionReader& source,
                               const std::string& parameters, const std::string& settingsText)
    : path_(path) {
    session::SessionMetadata metadata;
    metadata.robotId = source.metadata().robotId;
    const auto& values = source.metadata().values;
    if (const auto xs = values.find(session::metadata_key::kSensorX_m); xs != values.end()) {
        metadata.values[session::metadata_key::kSensorX_m] = xs->second;
    }
    metadata.values["rerun_of"] =
        QFileInfo(QString::fromStdString(source.path())).absoluteFilePath().toStdString();
    metadata.values["open_loop"] = "true";
    metadata.values["rerun_settings"] = settingsText;
    metadata.values["parameters"] = parameters;
    metadata.values["gait"] = "designed";
    try {
        writer_.emplace(path, metadata);
    } catch (const session::SessionError& e) {
        throw IoFailure(std::string("--record: ") + e.what());
    }
}

RerunRecording::~RerunRecording() {
    if (!done_) {
        writer_.reset();
        std::error_code error;
        for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
            std::filesystem::remove(path_ + suffix, error);
        }
    }
}

void RerunRecording::add(const session::LoopSample& s) {
    batch_.push_back(s);
    if (batch_.size() >= 4096) {
        flush();
    }
}

void RerunRecording::finish(const std::vector<session::ParameterSetRecord>& sets,
                            const std::string& ended) {
    flush();
    writer_->write({}, {}, sets);
    writer_->close(ended);
    done_ = true;
}

void RerunRecording::flush() {
    writer_->write(batch_, events_);
    batch_.clear();
    events_.clear();
}

} // namespace zmp::cli
