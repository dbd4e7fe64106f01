#include "session/SessionExportJob.h"

#include "session/CsvExport.h"
#include "session/ExportOutput.h"
#include "session/SessionError.h"

#include "control/Errors.h"
#include "control/TextFile.h"

#include <QFile>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>

namespace zmp::session {

namespace {

std::filesystem::path localPath(const QString& path) {
    return std::filesystem::path(QFile::encodeName(path).toStdString());
}

/// Where a sample is in the export, 0 .. 1: by arrival time over the span exported (a period
/// range by period), so that the fraction needs no count of the rows first.
class ExportSpan {
public:
    ExportSpan(SessionReader& reader, const SampleRange& range) {
        const auto span = reader.sampleSpan();
        if (!span) {
            return;
        }
        byPeriod_ = range.kind == SampleRange::Kind::Periods;
        if (byPeriod_) {
            first_ = static_cast<double>(range.firstPeriod);
            last_ = static_cast<double>(range.lastPeriod);
            const SessionSummary s = reader.summary();
            first_ = std::max(first_, static_cast<double>(s.firstPeriod));
            last_ = std::min(last_, static_cast<double>(s.lastPeriod));
            return;
        }
        const double origin = static_cast<double>(reader.timeOrigin_ns());
        first_ = static_cast<double>(span->first.arrival_ns);
        last_ = static_cast<double>(span->second.arrival_ns);
        if (range.kind == SampleRange::Kind::Time) {
            first_ = std::max(first_, origin + range.from_s * 1e9);
            last_ = std::min(last_, origin + range.to_s * 1e9);
        }
    }

    int permille(const LoopSample& s) const {
        const double at =
            byPeriod_ ? static_cast<double>(s.period) : static_cast<double>(s.arrival_ns);
        if (!(last_ > first_)) {
            return 1000;
        }
        return static_cast<int>(std::clamp((at - first_) / (last_ - first_), 0.0, 1.0) * 1000.0);
    }

private:
    bool byPeriod_ = false;
    double first_ = 0;
    double last_ = 0;
};

} // namespace

SessionExportJob::SessionExportJob(QObject* parent)
    : QObject(parent) {}

SessionExportJob::~SessionExportJob() {
    cancel();
    if (worker_.joinable()) {
        worker_.join();
    }
}

bool SessionExportJob::start(const Request& request, QString* why) {
    auto refuse = [why](const QString& text) {
        if (why) {
            *why = text;
        }
        return false;
    };
    if (running_) {
        return refuse(tr("an export is under way"));
    }
    if (request.output.isEmpty()) {
        return refuse(tr("no output file"));
    }
    if (const std::string problem =
            exportOutputProblem(localPath(request.output), localPath(request.session));
        !problem.empty()) {
        return refuse(QString::fromStdString(problem));
    }
    if (worker_.joinable()) {
        worker_.join(); // the last export's thread, already past its last signal
    }
    cancel_ = false;
    running_ = true;
    worker_ = std::thread([this, request] { run(request); });
    return true;
}

void SessionExportJob::cancel() {
    cancel_ = true;
}

void SessionExportJob::run(const Request& request) {
    enum class End { Finished, Cancelled, Failed };
    End end = End::Failed;
    QString why;
    std::size_t rows = 0;
    try {
        SessionReader reader(QFile::encodeName(request.session).toStdString());
        const ExportSpan span(reader, request.range);
        control::ReplacingFile file(localPath(request.output));
        int shown = -1;
        const ExportResult result = exportSamplesCsv(
            reader, request.range, file.stream(), [&](const LoopSample& s, std::size_t) {
                if (const int p = span.permille(s); p != shown) {
                    shown = p;
                    emit progressed(p);
                }
                return !cancel_.load(std::memory_order_relaxed);
            });
        rows = result.rows;
        if (result.complete) {
            file.commit(); // the whole CSV, or (a FileError) none of it
            end = End::Finished;
        } else {
            end = End::Cancelled; // the temporary file goes with `file`
        }
    } catch (const SessionError& e) {
        why = QString::fromUtf8(e.what());
    } catch (const control::FileError& e) {
        why = QString::fromUtf8(e.what());
    } catch (const std::exception& e) {
        why = QString::fromUtf8(e.what());
    }
    running_ = false;
    switch (end) {
    case End::Finished:
        emit progressed(1000);
        emit finished(request.output, static_cast<qulonglong>(rows));
        break;
    case End::Cancelled:
        emit cancelled(request.output);
        break;
    case End::Failed:
        emit failed(request.output, why);
        break;
    }
}

} // namespace zmp::session
