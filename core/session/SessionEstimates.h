#pragma once

#include "session/SessionEstimate.h"

#include <optional>
#include <string>
#include <vector>

namespace zmp::session {

/// α_e and H_e (eqs. 9-10) of several recorded walks, each on its own and pooled (the steps of
/// them all, each normalised by its own session's X_S): what the console's "Estimate α and H"
/// and H-law editor show. A file that cannot be read or gives no estimate is kept as an entry
/// with its reason, never dropped silently.
class SessionEstimates {
public:
    struct Entry {
        std::string path;
        std::optional<SessionEstimate> result; ///< its swing samples let go once pooled
        std::string error;                     ///< why there is no result
    };

    /// The most files at once (each is read and let go before the next).
    static constexpr std::size_t kMaxSessions = 10000;

    /// Reads and estimates each of `paths` (X_S each session's own); more than kMaxSessions
    /// are refused as entries of their own.
    static SessionEstimates of(const std::vector<std::string>& paths);

    /// Reads and estimates `path`: an entry with a result, or with the reason there is none.
    void add(const std::string& path);

    const std::vector<Entry>& entries() const { return entries_; }
    /// The estimates, in the order added, of the entries that have one.
    std::vector<const SessionEstimate*> results() const;
    /// Eqs. 9-10 over the steps of every session with a result; none when there is none.
    std::optional<estimation::SwingEstimate> pooled() const;

private:
    std::vector<Entry> entries_;
    PooledSwingEstimate pool_;
    bool pooledAny_ = false;
};

} // namespace zmp::session
