#include "LineInput.h"

#include "CliOptions.h"

#include "control/TextFile.h"

#include <QIODevice>

#include <cstdio>

namespace zmp::cli {

namespace {
constexpr qsizetype kChunkBytes = 64 * 1024;
constexpr auto kMaxLineBytes = static_cast<qsizetype>(control::bounds::kLineBytes);
} // namespace

LineInput::LineInput(QIODevice& device, QString source)
    : device_(device)
    , source_(std::move(source)) {}

LineInput::LineInput()
    : device_(standardInput_)
    , source_(QStringLiteral("stdin")) {
    if (!standardInput_.open(stdin, QIODevice::ReadOnly | QIODevice::Unbuffered)) {
        throw IoFailure(QStringLiteral("cannot read stdin: %1")
                            .arg(standardInput_.errorString())
                            .toStdString());
    }
}

bool LineInput::fill() {
    if (ended_) {
        return false;
    }
    // Keep the buffer to the line being read: drop the lines already handed out.
    if (start_ > 0) {
        buffer_.remove(0, start_);
        scanned_ -= start_;
        start_ = 0;
    }
    const qsizetype had = buffer_.size();
    buffer_.resize(had + kChunkBytes);
    const qint64 got = device_.read(buffer_.data() + had, kChunkBytes);
    if (got < 0) {
        buffer_.resize(had);
        throw IoFailure(
            QStringLiteral("cannot read %1: %2").arg(source_, device_.errorString()).toStdString());
    }
    buffer_.resize(had + static_cast<qsizetype>(got));
    if (got == 0) {
        ended_ = true;
    }
    return got > 0;
}

bool LineInput::next(QString* line, int number) {
    for (;;) {
        const qsizetype end = buffer_.indexOf('\n', scanned_);
        if (end >= 0 || (ended_ && start_ < buffer_.size())) {
            const qsizetype stop = end >= 0 ? end : buffer_.size();
            qsizetype length = stop - start_;
            if (length > 0 && buffer_.at(start_ + length - 1) == '\r') {
                --length;
            }
            if (length > kMaxLineBytes) {
                break;
            }
            *line = QString::fromUtf8(buffer_.constData() + start_, length);
            start_ = end >= 0 ? end + 1 : buffer_.size();
            scanned_ = start_;
            return true;
        }
        scanned_ = buffer_.size();
        if (buffer_.size() - start_ > kMaxLineBytes) {
            break;
        }
        if (!fill() && start_ >= buffer_.size()) {
            return false;
        }
    }
    throw UsageError(QStringLiteral("%1:%2: the line is longer than %3 MiB: not a CSV table "
                                    "(a device or a binary file?)")
                         .arg(source_)
                         .arg(number)
                         .arg(kMaxLineBytes >> 20)
                         .toStdString());
}

} // namespace zmp::cli
