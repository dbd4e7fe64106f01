// The C++ face of the wire codec (core/link: Encoder, Decoder, WireConversion).
// Oracles: the worked frames of docs/protocol.md (computed from the specification by a separate
// implementation), the unit definitions of the wire (1e-4 rad), and round trips with garbage
// whose position is known, so that which frames must survive is known in advance.
#include "link/Decoder.h"
#include "link/Encoder.h"
#include "link/WireConversion.h"

#include <QtTest>

#include <random>
#include <stdexcept>
#include <vector>

using namespace zmp::link;

namespace {

// docs/protocol.md, "Worked examples": the sensor frame with servo positions, sequence 0x0102.
const std::vector<std::uint8_t> kSensorExample{
    0x07, 0x10, 0x02, 0x01, 0x87, 0xD6, 0x12, 0x02, 0x10, 0x01, 0x04, 0x02, 0xF2, 0x01, 0x01,
    0x0A, 0xFF, 0x03, 0x2C, 0x01, 0x2D, 0x01, 0xFF, 0x0F, 0x07, 0x07, 0xE8, 0x03, 0x30, 0xF8,
    0xE8, 0x03, 0x01, 0x01, 0x01, 0x01, 0x01, 0x07, 0x74, 0x14, 0xEE, 0x6D, 0xF6, 0x7E, 0x00};
// The joint command answering it, sequence 7.
const std::vector<std::uint8_t> kCommandExample{
    0x03, 0x20, 0x07, 0x09, 0x02, 0x01, 0xE8, 0x03, 0x30, 0xF8, 0xE8, 0x03, 0x01,
    0x01, 0x01, 0x01, 0x01, 0x07, 0x8C, 0xEB, 0xC6, 0xFC, 0xC8, 0x57, 0x00};

std::vector<Frame> decodeAll(Decoder& decoder, const std::vector<std::uint8_t>& bytes) {
    std::vector<Frame> frames;
    decoder.feed(bytes, [&frames](const Frame& f) { frames.push_back(f); });
    return frames;
}

std::vector<std::uint8_t> toVector(const EncodedFrame& f) {
    return {f.bytes().begin(), f.bytes().end()};
}

SensorFrame sampleSensorFrame(std::uint32_t t) {
    SensorFrame s;
    s.robotTimeUs = t;
    s.status = HoldActive | Fallen;
    s.forces = {1, 2, 3, 4, 65535, 0, 4095, 2048};
    s.servoPositions = JointAngles{0.1, -0.2, 0.3, -0.4, 0.5, -0.6, 0.9599};
    return s;
}

} // namespace

class TestLinkCodec : public QObject {
    Q_OBJECT
private slots:
    void anglesUseTenThousandthsOfARadian() {
        QCOMPARE(wire::angleToWire(0.1, "x"), std::int16_t{1000});
        QCOMPARE(wire::angleToWire(-0.2, "x"), std::int16_t{-2000});
        QCOMPARE(wire::angleToWire(0.52359, "x"), std::int16_t{5236}); // 30 degrees, rounded
        QCOMPARE(wire::angleToWire(3.2767, "x"), std::int16_t{32767});
        QCOMPARE(wire::angleFromWire(-32768), -3.2768);
        QCOMPARE(wire::angleFromWire(5236), 0.5236);
    }

    void anglesBeyondTheWireRangeAreRefusedByName() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, wire::angleToWire(3.3, "x"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, wire::angleToWire(std::nan(""), "x"));
        Encoder encoder(10);
        JointCommand c;
        c.targets[3] = -4.0;
        try {
            encoder.encode(c);
            QFAIL("an out-of-range target was encoded");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains("target of the right hip"), e.what());
        }
        QCOMPARE(encoder.nextSeq(), std::uint16_t{10}); // nothing consumed
    }

    void encodesTheWorkedExamples() {
        Encoder encoder(0x0102);
        SensorFrame s;
        s.robotTimeUs = 1234567;
        s.forces = {512, 498, 0, 1023, 300, 301, 4095, 7};
        s.servoPositions = JointAngles{0.1, -0.2, 0.1, 0, 0, 0, 0.5236};
        std::vector<std::uint8_t> first = toVector(encoder.encode(s));
        QCOMPARE(first.front(), std::uint8_t{0x00}); // the lead-in before the first frame
        first.erase(first.begin());
        QCOMPARE(first, kSensorExample);

        Encoder console(7);
        const EncodedFrame e =
            console.encode(JointCommand{0x0102, {0.1, -0.2, 0.1, 0, 0, 0, -0.5236}});
        QCOMPARE(e.seq, std::uint16_t{7});
        std::vector<std::uint8_t> bytes = toVector(e);
        bytes.erase(bytes.begin());
        QCOMPARE(bytes, kCommandExample);
        // later frames carry no lead-in
        QCOMPARE(console.encode(Hold{}).data[0], std::uint8_t{0x03});
    }

    void decodesTheWorkedExamples() {
        Decoder decoder;
        std::vector<std::uint8_t> bytes{0x00};
        bytes.insert(bytes.end(), kSensorExample.begin(), kSensorExample.end());
        bytes.insert(bytes.end(), kCommandExample.begin(), kCommandExample.end());
        const auto frames = decodeAll(decoder, bytes);
        QCOMPARE(frames.size(), std::size_t{2});
        QCOMPARE(frames[0].seq, std::uint16_t{0x0102});
        const auto& s = std::get<SensorFrame>(frames[0].message);
        QCOMPARE(s.robotTimeUs, std::uint32_t{1234567});
        QCOMPARE(s.forces[7], std::uint16_t{7});
        QVERIFY(s.servoPositions.has_value());
        QCOMPARE((*s.servoPositions)[6], 0.5236);
        const auto& c = std::get<JointCommand>(frames[1].message);
        QCOMPARE(c.answersSeq, std::uint16_t{0x0102});
        QCOMPARE(c.targets[1], -0.2);
        QCOMPARE(decoder.stats().frames, std::uint32_t{2});
    }

    void roundTripsEveryMessage() {
        const std::vector<Message> sent{
            Hello{Role::Robot, 1, 0, 8, 7, true, 0xDEADBEEF, 10000},
            Heartbeat{123456789, std::uint16_t{77}},
            Heartbeat{5, std::nullopt},
            ErrorReport{ErrorCode::OutOfRange, 3, 99, "hip target beyond its limit"},
            sampleSensorFrame(4000000000u),
            SensorFrame{},
            JointCommand{65535, {-1, 1, -0.5, 0.5, 0, 3.2767, -3.2767}},
            Hold{HoldMode::Release},
        };
        Encoder encoder(65530);
        Decoder decoder;
        std::vector<std::uint8_t> bytes;
        for (const auto& m : sent) {
            const auto f = toVector(encoder.encode(m));
            bytes.insert(bytes.end(), f.begin(), f.end());
        }
        const auto frames = decodeAll(decoder, bytes);
        QCOMPARE(frames.size(), sent.size());
        for (std::size_t i = 0; i < sent.size(); ++i) {
            QCOMPARE(frames[i].seq, static_cast<std::uint16_t>(65530 + i));
            QCOMPARE(frames[i].message.index(), sent[i].index());
        }
        const auto& h = std::get<Hello>(frames[0].message);
        QCOMPARE(h.robotId, 0xDEADBEEFu);
        QVERIFY(h.reportsServoPositions);
        QCOMPARE(std::get<Heartbeat>(frames[1].message).echoSeq, std::optional<std::uint16_t>(77));
        QVERIFY(!std::get<Heartbeat>(frames[2].message).echoSeq);
        QCOMPARE(std::get<ErrorReport>(frames[3].message).text,
                 std::string("hip target beyond its limit"));
        const auto& s = std::get<SensorFrame>(frames[4].message);
        QVERIFY(s.has(Fallen) && s.has(HoldActive) && !s.has(ServoFault));
        QCOMPARE(s.forces, sampleSensorFrame(0).forces);
        QCOMPARE((*s.servoPositions)[6], 0.9599);
        QVERIFY(!std::get<SensorFrame>(frames[5].message).servoPositions);
        QVERIFY(!std::get<SensorFrame>(frames[5].message).has(ServoPositionsPresent));
        QCOMPARE(std::get<JointCommand>(frames[6].message).targets[5], 3.2767);
        QCOMPARE(std::get<Hold>(frames[7].message).mode, HoldMode::Release);
        QCOMPARE(decoder.stats().seqGaps, std::uint32_t{0});
    }

    void longErrorTextIsCutToThirtyTwoCharacters() {
        Encoder encoder;
        Decoder decoder;
        const std::string text(50, 'x');
        const auto frames =
            decodeAll(decoder, toVector(encoder.encode(ErrorReport{ErrorCode::Other, 0, 0, text})));
        QCOMPARE(frames.size(), std::size_t{1});
        QCOMPARE(std::get<ErrorReport>(frames[0].message).text, std::string(32, 'x'));
    }

    // Garbage bursts between frames at known places: every frame not touched by a burst is
    // decoded, nothing else is, and the counters see every burst.
    void garbageBetweenFramesCostsOnlyTheFrameItTouches() {
        std::mt19937 rng(2024);
        std::uniform_int_distribution<int> byte(0, 255);
        Encoder encoder;
        Decoder decoder;
        std::vector<std::uint8_t> bytes;
        int expected = 0;
        int bursts = 0;
        for (int i = 0; i < 2000; ++i) {
            const auto f =
                toVector(encoder.encode(sampleSensorFrame(static_cast<std::uint32_t>(i))));
            bytes.insert(bytes.end(), f.begin(), f.end());
            ++expected;
            if (i % 10 == 3) {
                // garbage that does not end in a delimiter merges with the next frame: lost
                for (int k = 0; k < 1 + i % 37; ++k) {
                    bytes.push_back(static_cast<std::uint8_t>(byte(rng) | 1));
                }
                --expected;
                ++bursts;
            }
        }
        const auto frames = decodeAll(decoder, bytes);
        QCOMPARE(static_cast<int>(frames.size()), expected);
        const DecoderStats st = decoder.stats();
        QCOMPARE(static_cast<int>(st.crcFailures + st.framingErrors), bursts);
        QCOMPARE(static_cast<int>(st.resyncs), bursts);
        QCOMPARE(static_cast<int>(st.seqGaps), bursts);
    }

    void resynchroniseDropsAPartialFrameSilently() {
        Encoder encoder;
        Decoder decoder;
        auto f = toVector(encoder.encode(Hold{}));
        std::vector<std::uint8_t> half(f.begin(), f.begin() + 4);
        QVERIFY(decodeAll(decoder, half).empty());
        decoder.resynchronise();
        encoder.restart(); // the far end reopened: its next frame has a lead-in again
        const auto frames = decodeAll(decoder, toVector(encoder.encode(Hold{})));
        QCOMPARE(frames.size(), std::size_t{1});
        QCOMPARE(decoder.stats().crcFailures + decoder.stats().framingErrors, std::uint32_t{0});
    }
};

QTEST_APPLESS_MAIN(TestLinkCodec)
#include "tst_LinkCodec.moc"
