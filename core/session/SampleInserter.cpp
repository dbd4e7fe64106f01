#include "session/SampleInserter.h"

#include "session/InsertSql.h"

namespace zmp::session {

SampleInserter::SampleInserter(SqliteDatabase& database)
    : columns_(sampleColumns())
    , one_(database.prepare(insertSql(sessionTable("samples"), 1)))
    , many_(database.prepare(insertSql(sessionTable("samples"), kRowsPerStatement))) {}

void SampleInserter::bindRow(SqliteStatement& statement, int firstParameter,
                             const LoopSample& sample) {
    int index = firstParameter;
    for (const SampleColumn& c : columns_) {
        if (c.integer) {
            statement.bind(index++, c.getInteger(sample));
        } else {
            statement.bind(index++, c.getReal(sample));
        }
    }
}

void SampleInserter::add(const LoopSample& sample) {
    held_[heldCount_++] = &sample;
    if (heldCount_ < kRowsPerStatement) {
        return;
    }
    // Every parameter is bound again before each step: no clearing of the old bindings needed.
    const int perRow = static_cast<int>(columns_.size());
    for (std::size_t row = 0; row < kRowsPerStatement; ++row) {
        bindRow(many_, 1 + static_cast<int>(row) * perRow, *held_[row]);
    }
    heldCount_ = 0;
    many_.step();
    many_.reset();
}

void SampleInserter::finish() {
    for (std::size_t row = 0; row < heldCount_; ++row) {
        bindRow(one_, 1, *held_[row]);
        one_.step();
        one_.reset();
    }
    heldCount_ = 0;
}

void SampleInserter::abandon() noexcept {
    heldCount_ = 0;
    one_.reset();
    many_.reset();
}

} // namespace zmp::session
