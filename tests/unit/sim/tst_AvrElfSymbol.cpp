// sim/avr's reading of a firmware ELF's symbol table (ElfSymbol), where zmp-avr-board finds the
// firmware's counters in the AVR's RAM (docs/avr.md, "Counters"). Oracle: ELF32 files laid out
// here by hand after the ELF specification (a header, a null section, the symbol table and its
// string table), and files that are no ELF or are cut short.
#include "sim/avr/AvrMcu.h"
#include "sim/avr/ElfSymbol.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

using namespace zmp;

namespace {

void put16(std::vector<char>& b, std::size_t at, std::uint16_t v) {
    b[at] = static_cast<char>(v & 0xFF);
    b[at + 1] = static_cast<char>(v >> 8);
}

void put32(std::vector<char>& b, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        b[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xFF);
    }
}

/// An ELF32 little-endian file with two symbols: "zmp_avr_counters" at 0x80022F and "main" at
/// 0x1A2. Layout: header (52 bytes), string table at 52, symbols at 96 (3 x 16), section
/// headers at 144 (3 x 40: null, .symtab, .strtab).
std::vector<char> smallElf() {
    std::vector<char> b(144 + 3 * 40, 0);
    const char ident[] = {0x7F, 'E', 'L', 'F', 1 /* 32-bit */, 1 /* little-endian */, 1};
    std::memcpy(b.data(), ident, sizeof ident);
    put16(b, 16, 2);                                     // e_type: executable
    put16(b, 18, 83);                                    // e_machine: AVR
    put32(b, 20, 1);                                     // e_version
    put32(b, 32, 144);                                   // e_shoff
    put16(b, 40, 52);                                    // e_ehsize
    put16(b, 46, 40);                                    // e_shentsize
    put16(b, 48, 3);                                     // e_shnum
    const char strings[] = "\0zmp_avr_counters\0main\0"; // names at 1 and 18
    std::memcpy(b.data() + 52, strings, sizeof strings);
    // symbol 0 is the null symbol; 1: zmp_avr_counters; 2: main
    put32(b, 96 + 16, 1);
    put32(b, 96 + 16 + 4, 0x80022F);
    put32(b, 96 + 32, 18);
    put32(b, 96 + 32 + 4, 0x1A2);
    // section 1: .symtab (type 2), link 2, offset 96, size 48, entsize 16
    put32(b, 144 + 40 + 4, 2);
    put32(b, 144 + 40 + 16, 96);
    put32(b, 144 + 40 + 20, 48);
    put32(b, 144 + 40 + 24, 2);
    put32(b, 144 + 40 + 36, 16);
    // section 2: .strtab (type 3), offset 52, size of the strings
    put32(b, 144 + 80 + 4, 3);
    put32(b, 144 + 80 + 16, 52);
    put32(b, 144 + 80 + 20, sizeof strings);
    return b;
}

std::string writeFile(const QTemporaryDir& dir, const char* name, const std::vector<char>& b) {
    const std::string path = dir.filePath(QString::fromLatin1(name)).toStdString();
    std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
    return path;
}

} // namespace

class TestAvrElfSymbol : public QObject {
    Q_OBJECT
private slots:
    void aSymbolIsFoundByItsWholeName() {
        QTemporaryDir dir;
        const auto path = writeFile(dir, "small.elf", smallElf());
        QCOMPARE(sim::avr::elfSymbol(path, "zmp_avr_counters"),
                 std::optional<std::uint32_t>(0x80022F));
        QCOMPARE(sim::avr::elfSymbol(path, "main"), std::optional<std::uint32_t>(0x1A2));
        QVERIFY(!sim::avr::elfSymbol(path, "zmp_avr").has_value()); // a prefix is not the name
        QVERIFY(!sim::avr::elfSymbol(path, "robot").has_value());
    }

    void aFileThatIsNoElfOrIsCutShortIsRefused() {
        QTemporaryDir dir;
        QVERIFY_THROWS_EXCEPTION(
            sim::avr::AvrError,
            sim::avr::elfSymbol(writeFile(dir, "text.elf", std::vector<char>(64, 'x')), "main"));
        auto cut = smallElf();
        cut.resize(150); // the section headers are beyond the end
        QVERIFY_THROWS_EXCEPTION(sim::avr::AvrError,
                                 sim::avr::elfSymbol(writeFile(dir, "cut.elf", cut), "main"));
        auto far = smallElf();
        put32(far, 144 + 40 + 16, 1u << 30); // the symbol table's offset far beyond the end
        QVERIFY_THROWS_EXCEPTION(sim::avr::AvrError,
                                 sim::avr::elfSymbol(writeFile(dir, "far.elf", far), "main"));
        QVERIFY_THROWS_EXCEPTION(
            sim::avr::AvrError,
            sim::avr::elfSymbol(dir.filePath("absent.elf").toStdString(), "main"));
    }
};

QTEST_GUILESS_MAIN(TestAvrElfSymbol)
#include "tst_AvrElfSymbol.moc"
