#pragma once
// Gait files the tests share (docs/gait.md, "Gait from file"): the generated sample, and a
// malformed one with the message that must name its line and column.
#include <QFile>
#include <QString>
#include <QTemporaryDir>

namespace zmp::test {

inline const QString kGaitSample =
    QStringLiteral(ZMP_SOURCE_DIR "/resources/gait/human-like-cycle.csv");

/// What a refusal of malformedGaitFile() says, after the file's path.
inline const QString kMalformedGaitMessage =
    QStringLiteral(":3, column 'ankle_left_deg': not a number");

/// Writes bad.csv into `dir`: its second data row (line 3) has "x" for ankle_left_deg.
inline QString malformedGaitFile(const QTemporaryDir& dir) {
    const QString path = dir.filePath(QStringLiteral("bad.csv"));
    QFile f(path);
    if (f.open(QIODevice::WriteOnly)) {
        f.write("t_s,hip_left_deg,knee_left_deg,ankle_left_deg,hip_right_deg,knee_right_deg,"
                "ankle_right_deg\n0,1,2,3,4,5,6\n0.1,1,2,x,4,5,6\n");
    }
    return path;
}

} // namespace zmp::test
