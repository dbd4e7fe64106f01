// The robot description's reader facing hostile files (issue 12): a number beyond a double is
// a DescriptionError naming its line, not an escaped library exception; the file's own bytes
// (an unknown key with an ESC sequence) are escaped in messages; /dev/zero is refused within
// the bound. Oracle: the text of the paper's robot, edited here.
#include "robot/DescriptionError.h"
#include "robot/DescriptionLoader.h"

#include <QtTest>

#include <string>

using namespace zmp::robot;

namespace {

std::string message(std::string_view json) {
    try {
        parseRobotDescription(json);
    } catch (const DescriptionError& e) {
        return e.what();
    }
    return "accepted";
}

// The paper's robot with the first occurrence of `key`'s value replaced by `value`.
std::string edited(const std::string& key, const std::string& value, int* line) {
    std::string json(paperRobotJson());
    const auto at = json.find("\"" + key + "\"");
    const auto colon = json.find(':', at);
    const auto end = json.find_first_of(",}\n", colon);
    json.replace(colon + 1, end - colon - 1, " " + value);
    *line =
        1 + static_cast<int>(std::count(json.begin(), json.begin() + static_cast<long>(at), '\n'));
    return json;
}

} // namespace

class TestDescriptionInput : public QObject {
    Q_OBJECT
private slots:
    void aNumberBeyondADoubleNamesItsLine() {
        int line = 0;
        const std::string json = edited("mass_kg", "1e400", &line);
        const std::string m = message(json);
        QVERIFY2(m.find("1e400") != std::string::npos, m.c_str());
        QVERIFY2(m.find("line " + std::to_string(line)) != std::string::npos, m.c_str());
    }

    void theFilesBytesAreEscaped() {
        std::string json(paperRobotJson());
        json.insert(json.find('{') + 1, "\"evil\\u001b[2J\": 1,"); // ESC, as JSON escapes it
        const std::string m = message(json);
        QVERIFY2(m.find('\x1b') == std::string::npos, m.c_str());
        QVERIFY2(m.find("unknown key 'evil\\x1b[2J'") != std::string::npos, m.c_str());
    }

    void anEndlessFileIsRefused() {
        try {
            loadRobotDescription("/dev/zero");
            QFAIL("read /dev/zero");
        } catch (const DescriptionError& e) {
            QVERIFY2(std::string(e.what()).find("MiB") != std::string::npos, e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestDescriptionInput)
#include "tst_DescriptionInput.moc"
