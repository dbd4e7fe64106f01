// sim/avr's reading of the AVR's pins (docs/avr.md): servo pulses timed in the AVR's cycles
// read as joint targets, and the EEPROM image a programmed board starts with. Oracles: the
// pulse convention of docs/avr.md (1 ms the joint's lower limit, 2 ms its upper limit, linear
// in between) worked by hand from the paper robot's limits, and the EEPROM layout written
// there.
#include "sim/avr/EepromImage.h"
#include "sim/avr/ServoPulses.h"

#include "robot/DescriptionLoader.h"

#include <QtTest>

#include <cmath>
#include <cstring>

using namespace zmp;

namespace {

constexpr std::uint32_t kHz = 16'000'000; // 16 cycles a microsecond

} // namespace

class TestAvrServoPulses : public QObject {
    Q_OBJECT
private slots:
    void aPulseIsReadAsATargetWithinTheJointsRange() {
        const auto d = robot::paperRobot();
        sim::JointVector start{};
        start.fill(0.123);
        sim::avr::ServoPulses pulses(d, kHz, start);
        // Left knee, limits -0.05 .. 2.09 rad: 1.25 ms is a quarter of the way.
        QVERIFY(!pulses.edge(1, true, 1000).has_value());
        QVERIFY(!pulses.edge(1, false, 1000 + 1250 * 16).has_value());
        QCOMPARE(pulses.widthsUs()[1], 1250.0);
        QVERIFY(std::fabs(pulses.targetRad(1, 1250) - (-0.05 + 0.25 * 2.14)) < 1e-12);
        // 1 ms and 2 ms are the limits; a little beyond is the limit (a servo clamps).
        QVERIFY(std::fabs(pulses.targetRad(0, 1000) - (-1.57)) < 1e-12);
        QVERIFY(std::fabs(pulses.targetRad(0, 2000) - 0.52) < 1e-12);
        QVERIFY(std::fabs(pulses.targetRad(0, 2050) - 0.52) < 1e-12);
        // The frame ends with the last servo's pulse: the targets, the others kept as they were.
        QVERIFY(pulses.edge(6, true, 50'000).has_value() == false);
        const auto frame = pulses.edge(6, false, 50'000 + 1500 * 16);
        QVERIFY(frame.has_value());
        QVERIFY(std::fabs((*frame)[6] - 0.0) < 1e-12); // lateral -1 .. 1 rad, 1.5 ms: the middle
        QVERIFY(std::fabs((*frame)[1] - (-0.05 + 0.25 * 2.14)) < 1e-12);
        QCOMPARE((*frame)[0], 0.123);
        QCOMPARE(pulses.refused(), std::uint64_t{0});
    }

    void whatIsNoServoPulseIsRefusedAndAFallWithoutARiseIsNoPulse() {
        const auto d = robot::paperRobot();
        sim::avr::ServoPulses pulses(d, kHz, {});
        QVERIFY(!pulses.edge(2, false, 500).has_value()); // the pin set low at reset
        QCOMPARE(pulses.widthsUs()[2], 0.0);
        pulses.edge(2, true, 1000);
        pulses.edge(2, false, 1000 + 500 * 16); // 0.5 ms
        pulses.edge(2, true, 100'000);
        pulses.edge(2, false, 100'000 + 2500 * 16); // 2.5 ms
        QCOMPARE(pulses.refused(), std::uint64_t{2});
        QCOMPARE(pulses.widthsUs()[2], 0.0);
    }

    void theEepromIsErasedWithoutAKeyAndHoldsKeyAndSeedWithOne() {
        const auto erased = sim::avr::eepromImage(std::nullopt);
        QCOMPARE(erased.size(), std::size_t{32});
        for (const auto b : erased) {
            QCOMPARE(b, std::uint8_t{0xFF});
        }
        link::LinkKey key{};
        for (std::size_t i = 0; i < key.size(); ++i) {
            key[i] = static_cast<std::uint8_t>(0xA0 + i);
        }
        const auto a = sim::avr::eepromImage(key);
        const auto b = sim::avr::eepromImage(key);
        QCOMPARE(std::memcmp(a.data(), "ZMPK", 4), 0);
        QCOMPARE(std::memcmp(a.data() + 4, key.data(), 16), 0);
        for (int i = 28; i < 32; ++i) {
            QCOMPARE(a[i], std::uint8_t{0}); // no boot counted yet
        }
        // Each board programmed gets its own seed.
        QVERIFY(std::memcmp(a.data() + 20, b.data() + 20, 8) != 0);
    }
};

QTEST_GUILESS_MAIN(TestAvrServoPulses)
#include "tst_AvrServoPulses.moc"
