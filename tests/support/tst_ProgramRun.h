#pragma once
// Running one of the project's programs from a test, as a script would: its arguments, what it
// reads on standard input, its exit code and what it printed (the tests' one way to do this).

#include <QByteArray>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <functional>

namespace zmp::test {

/// What a program did. exitCode: its exit code, or -1 timed out (killed), -2 crashed, -3 did
/// not start (err says which).
struct ProgramRun {
    int exitCode = -1;
    QByteArray out;
    QString err;
    QString outText() const { return QString::fromUtf8(out); }
};

/// The same, its output as text.
struct ProgramTextRun {
    int exitCode = -1;
    QString out;
    QString err;
};

inline ProgramTextRun asText(const ProgramRun& r) {
    return {r.exitCode, r.outText(), r.err};
}

struct ProgramOptions {
    QByteArray input;       ///< written to its standard input, which is then closed
    int timeout_ms = 20000; ///< killed after this long
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    /// Run in the child between fork and exec (a resource limit, say); none when empty.
    std::function<void()> inChild;
};

inline ProgramRun runProgram(const QString& program, const QStringList& arguments,
                             const ProgramOptions& options = {}) {
    QProcess process;
    process.setProcessEnvironment(options.environment);
    if (options.inChild) {
        process.setChildProcessModifier(options.inChild);
    }
    process.start(program, arguments);
    if (!process.waitForStarted(options.timeout_ms)) {
        return {-3, {}, QStringLiteral("cannot start %1").arg(program)};
    }
    process.write(options.input);
    process.closeWriteChannel();
    if (!process.waitForFinished(options.timeout_ms)) {
        process.kill();
        process.waitForFinished();
        return {-1, {}, QStringLiteral("timed out")};
    }
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2,
            process.readAllStandardOutput(), QString::fromUtf8(process.readAllStandardError())};
}

#ifdef ZMPCTL_PATH
/// The build's own zmpctl (ZMPCTL_PATH, the test's compile definition): the tests' one runner
/// of it. The default time is for lock-step walks at a busy machine's pace (ctest's own
/// timeout ends a test before it); `input` goes to its standard input.
inline ProgramRun zmpctl(const QStringList& arguments, int timeout_ms = 600000,
                         const QByteArray& input = {}) {
    ProgramOptions options;
    options.input = input;
    options.timeout_ms = timeout_ms;
    return runProgram(QStringLiteral(ZMPCTL_PATH), arguments, options);
}

/// The same, its output as text.
inline ProgramTextRun zmpctlText(const QStringList& arguments, const QByteArray& input = {}) {
    return asText(zmpctl(arguments, 600000, input));
}
#endif

} // namespace zmp::test
