// Replays the fuzz target (tests/fuzz/fuzz_decoder.cpp) under the project's compiler: every seed
// of the corpus, then mutations of them (bit flips, cuts, splices, random bytes) from a fixed
// seed. The target aborts on any broken invariant, so this suite fails if one breaks between
// fuzzing runs, and it keeps the target building where clang and libFuzzer are not.
#include <QDir>
#include <QtTest>

#include <cstdint>
#include <random>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::vector<std::uint8_t>> seeds() {
    std::vector<std::vector<std::uint8_t>> all;
    const QDir dir(QStringLiteral(ZMP_SOURCE_DIR "/tests/fuzz/corpus"));
    for (const QFileInfo& f : dir.entryInfoList(QDir::Files, QDir::Name)) {
        QFile file(f.filePath());
        if (file.open(QIODevice::ReadOnly)) {
            const QByteArray b = file.readAll();
            all.emplace_back(b.begin(), b.end());
        }
    }
    return all;
}

} // namespace

class TestProtocolFuzzCorpus : public QObject {
    Q_OBJECT
private slots:
    void seedsPass() {
        const auto all = seeds();
        QVERIFY(all.size() >= 10);
        for (const auto& s : all) {
            QCOMPARE(LLVMFuzzerTestOneInput(s.data(), s.size()), 0);
        }
    }

    void mutationsPass() {
        const auto all = seeds();
        std::mt19937 rng(99);
        std::uniform_int_distribution<int> byte(0, 255);
        for (int round = 0; round < 20000; ++round) {
            std::vector<std::uint8_t> input = all[static_cast<std::size_t>(round) % all.size()];
            switch (round % 4) {
            case 0: // bit flips
                for (int k = 0; k < 1 + round % 3 && !input.empty(); ++k) {
                    input[static_cast<std::size_t>(byte(rng)) % input.size()] ^=
                        static_cast<std::uint8_t>(1u << (byte(rng) % 8));
                }
                break;
            case 1: // a cut
                input.resize(static_cast<std::size_t>(byte(rng)) % (input.size() + 1));
                break;
            case 2: { // a splice with another seed
                const auto& other = all[static_cast<std::size_t>(byte(rng)) % all.size()];
                input.insert(input.begin() +
                                 static_cast<std::ptrdiff_t>(static_cast<std::size_t>(byte(rng)) %
                                                             (input.size() + 1)),
                             other.begin(), other.end());
                break;
            }
            default: // random bytes
                input.assign(static_cast<std::size_t>(byte(rng)) % 64, 0);
                for (auto& b : input) {
                    b = static_cast<std::uint8_t>(byte(rng));
                }
            }
            QCOMPARE(LLVMFuzzerTestOneInput(input.data(), input.size()), 0);
        }
    }
};

QTEST_APPLESS_MAIN(TestProtocolFuzzCorpus)
#include "tst_ProtocolFuzzCorpus.moc"
