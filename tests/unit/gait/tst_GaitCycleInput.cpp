// The gait cycle's reader facing hostile files (issue 12): a very wide header is read in linear
// time (a hash of the names), an endless file (/dev/zero) is refused within the bound, and the
// file's bytes are escaped in its messages. Oracle: the format of docs/gait.md.
#include "gait/GaitCycle.h"

#include <QtTest>

#include <string>

using namespace zmp::gait;

namespace {

std::string message(const std::string& text) {
    try {
        GaitCycle::parse(text, "g.csv");
    } catch (const GaitFileError& e) {
        return e.what();
    }
    return "accepted";
}

} // namespace

class TestGaitCycleInput : public QObject {
    Q_OBJECT
private slots:
    void aWideHeaderIsReadInLinearTime() {
        // 600,000 columns, the last named as the first: 1.8e11 comparisons before (minutes), a
        // hash now; the test's limit (60 s) fails the quadratic scan.
        std::string header;
        for (int i = 0; i < 600000; ++i) {
            header += "x" + std::to_string(i) + ",";
        }
        header += "x0\n";
        const std::string m = message(header);
        QVERIFY2(m.find("g.csv:1, column 'x0': given twice in the header") != std::string::npos,
                 m.substr(0, 200).c_str());
    }

    void anEndlessFileIsRefused() {
        try {
            GaitCycle::read("/dev/zero");
            QFAIL("read /dev/zero");
        } catch (const GaitFileError& e) {
            QVERIFY2(std::string(e.what()).find("MiB") != std::string::npos, e.what());
        }
    }

    void theFilesBytesAreEscaped() {
        const std::string m = message("phase,hip_left_deg\x1b[2J\n");
        QVERIFY2(m.find('\x1b') == std::string::npos, m.c_str());
        const std::string n =
            message("phase,hip_left_deg,knee_left_deg,ankle_left_deg,hip_right_deg,knee_right_deg,"
                    "ankle_right_deg\n0,\x1b]0;x\x07,0,0,0,0,0\n");
        QVERIFY2(n.find('\x1b') == std::string::npos && n.find("\\x1b") != std::string::npos,
                 n.c_str());
    }
};

QTEST_GUILESS_MAIN(TestGaitCycleInput)
#include "tst_GaitCycleInput.moc"
