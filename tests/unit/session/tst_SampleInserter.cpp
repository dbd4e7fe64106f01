// SessionWriter's sample rows, many a statement: rows given in blocks of every size around the
// statement's row count read back exactly and in order; a row refused in the middle of a
// many-row statement, or among the rest written one by one, undoes the whole write (all or
// nothing) and leaves the writer able to write again.
#include "tst_SessionTestData.h"

#include "session/SampleBlock.h"
#include "session/SampleInserter.h"
#include "session/SessionError.h"
#include "session/SessionReader.h"
#include "session/SessionWriter.h"

#include <QTemporaryDir>
#include <QtTest>

#include <sqlite3.h>

using namespace zmp::session;
namespace data = zmp::session::testdata;

namespace {

constexpr int kPerStatement = static_cast<int>(SampleInserter::kRowsPerStatement);

// Runs SQL on the file through a connection of its own, as another program would.
bool sql(const std::string& path, const char* statement) {
    sqlite3* db = nullptr;
    bool ok = sqlite3_open(path.c_str(), &db) == SQLITE_OK &&
              sqlite3_exec(db, statement, nullptr, nullptr, nullptr) == SQLITE_OK;
    sqlite3_close(db);
    return ok;
}

int rowCount(const std::string& path) {
    sqlite3* db = nullptr;
    sqlite3_stmt* statement = nullptr;
    int n = -1;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK &&
        sqlite3_prepare_v2(db, "SELECT count(*) FROM samples", -1, &statement, nullptr) ==
            SQLITE_OK &&
        sqlite3_step(statement) == SQLITE_ROW) {
        n = sqlite3_column_int(statement, 0);
    }
    sqlite3_finalize(statement);
    sqlite3_close(db);
    return n;
}

// data::sample(from) .. data::sample(to - 1).
std::vector<LoopSample> samples(int from, int to) {
    std::vector<LoopSample> out;
    for (int i = from; i < to; ++i) {
        out.push_back(data::sample(i));
    }
    return out;
}

// A trigger that refuses the row of data::sample(i): another program's rule the file enforces.
std::string refuseSample(int i) {
    return "CREATE TRIGGER refuse BEFORE INSERT ON samples WHEN NEW.period = " +
           std::to_string(data::sample(i).period) + " BEGIN SELECT RAISE(ABORT, 'refused'); END";
}

} // namespace

class TestSampleInserter : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    std::string path(const char* name) const {
        return dir_.filePath(QString::fromLatin1(name)).toStdString();
    }

    static void verifyFile(const std::string& file, int expected) {
        const auto read = SessionReader(file).samples();
        QCOMPARE(read.size(), static_cast<std::size_t>(expected));
        for (int i = 0; i < expected; ++i) {
            const QString d = data::difference(read[static_cast<std::size_t>(i)], data::sample(i));
            QVERIFY2(d.isEmpty(), qPrintable(QStringLiteral("sample %1: %2").arg(i).arg(d)));
        }
    }

private slots:
    void blocksOfEverySizeReadBackInOrder() {
        const std::string file = path("blocks.db");
        SessionWriter writer(file, {});
        const int sizes[] = {0,
                             1,
                             kPerStatement - 1,
                             kPerStatement,
                             kPerStatement + 1,
                             2 * kPerStatement,
                             2 * kPerStatement + 1,
                             5,
                             0};
        std::vector<SampleBlock> blocks;
        int next = 0;
        for (int size : sizes) {
            SampleBlock& block = blocks.emplace_back();
            for (const LoopSample& s : samples(next, next + size)) {
                block.push(s);
            }
            next += size;
        }
        writer.writeBlocks(blocks, {});
        const int first = next;
        const auto more = samples(first, first + 3 * kPerStatement + 2); // one span
        writer.write(more, {});
        next += static_cast<int>(more.size());
        writer.write(std::span<const LoopSample>{}, {}); // nothing, still a valid write
        writer.close();
        verifyFile(file, next);
        QCOMPARE(SessionReader(file).summary().samples, static_cast<std::uint64_t>(next));
    }

    void aRowRefusedMidStatementUndoesTheWholeWrite_data() {
        QTest::addColumn<int>("refused");
        QTest::newRow("in a many-row statement") << 10 + kPerStatement + kPerStatement / 2;
        QTest::newRow("among the rest, one a statement") << 10 + 3 * kPerStatement + 2;
    }

    void aRowRefusedMidStatementUndoesTheWholeWrite() {
        QFETCH(int, refused);
        const std::string file =
            dir_.filePath(QString::fromLatin1(QTest::currentDataTag()) + QStringLiteral(".db"))
                .toStdString();
        SessionWriter writer(file, {});
        writer.write(samples(0, 10), {});
        QVERIFY(sql(file, refuseSample(refused).c_str()));
        const auto batch = samples(10, 10 + 3 * kPerStatement + 4);
        QVERIFY_THROWS_EXCEPTION(SessionError, writer.write(batch, {}));
        QCOMPARE(rowCount(file), 10); // none of the batch, not even the rows before the refusal
        QVERIFY(sql(file, "DROP TRIGGER refuse"));
        writer.write(batch, {}); // the statements were left ready for another write
        writer.close();
        verifyFile(file, 10 + static_cast<int>(batch.size()));
    }
};

QTEST_GUILESS_MAIN(TestSampleInserter)
#include "tst_SampleInserter.moc"
