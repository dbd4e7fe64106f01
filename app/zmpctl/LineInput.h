#pragma once

#include <QByteArray>
#include <QFile>
#include <QString>

namespace zmp::cli {

/// Lines of a text input (a CSV file or standard input), each within control::bounds::kLineBytes
/// bytes. It reads the device in chunks and looks for the end of a line only in the bytes it has
/// not looked at yet, so a line costs time linear in its length: QTextStream::readLineInto scans
/// its whole buffer again after each chunk, quadratic in the length of an endless line
/// (/dev/zero took minutes under AddressSanitizer).
class LineInput {
public:
    /// `source` names the input in messages ("stdin", a path).
    LineInput(QIODevice& device, QString source);
    /// Lines of standard input ("stdin").
    LineInput();

    /// The next line, UTF-8 decoded, without its "\n" or "\r\n", into *line; false at the end of
    /// the input. Throws UsageError "SOURCE:NUMBER: the line is longer than ..." beyond the
    /// bound (`number` is the line's number, for that message) and IoFailure when a read fails.
    bool next(QString* line, int number);

    const QString& source() const { return source_; }

private:
    /// Reads one more chunk; false at the end of the input.
    bool fill();

    QFile standardInput_; ///< the device when reading standard input
    QIODevice& device_;
    QString source_;
    QByteArray buffer_;
    qsizetype start_ = 0;   ///< where the next line begins in buffer_
    qsizetype scanned_ = 0; ///< buffer_ before this holds no '\n' after start_
    bool ended_ = false;
};

} // namespace zmp::cli
