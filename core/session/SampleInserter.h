#pragma once

#include "session/LoopSample.h"
#include "session/SessionSchema.h"
#include "session/SqliteDatabase.h"

#include <array>
#include <cstddef>
#include <span>

namespace zmp::session {

/// Appends samples to a session file's samples table, inside the caller's transaction:
/// kRowsPerStatement rows a statement (one statement's fixed cost shared by as many rows), the
/// rest one a statement. Rows go in the order given. SessionWriter's; not thread-safe.
class SampleInserter {
public:
    static constexpr std::size_t kRowsPerStatement = 32;

    /// Prepares both statements on `database`, which must outlive this.
    explicit SampleInserter(SqliteDatabase& database);

    /// Queues `sample` for the next statement; writes kRowsPerStatement rows once it has them.
    /// The sample must stay where it is until finish() (only its address is kept).
    void add(const LoopSample& sample);
    /// Writes the rows still held, one a statement.
    void finish();
    /// After a failure: forgets the rows held and resets both statements (a statement that
    /// failed mid-step must be reset before the transaction can be rolled back). Never throws.
    void abandon() noexcept;

private:
    void bindRow(SqliteStatement& statement, int firstParameter, const LoopSample& sample);

    std::span<const SampleColumn> columns_;
    SqliteStatement one_;
    SqliteStatement many_;
    std::array<const LoopSample*, kRowsPerStatement> held_{};
    std::size_t heldCount_ = 0;
};

} // namespace zmp::session
