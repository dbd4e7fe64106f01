#pragma once

#include "session/LoopSample.h"
#include "session/ParameterSetRecord.h"
#include "session/PerformanceIndexes.h"
#include "session/RecordingSummary.h"
#include "session/SessionMetadata.h"

#include <cstdint>
#include <string>

namespace zmp::session {

/// Keeps what the summary needs as the rows are written (O(1) a sample, no allocation): the
/// first and last arrival, the walk's indexes (eqs. 12-13, X_S from the metadata's sensor_x_m,
/// else the paper's), the parameters in force last (the last parameter set, else the
/// metadata's `parameters`). SessionWriter's; written into the file at close.
class RecordingTally {
public:
    explicit RecordingTally(const SessionMetadata& metadata);

    void add(const LoopSample& sample);
    void add(const ParameterSetRecord& parameters);

    /// The summary of what was added; `ended` says how the recording ended; `gait` the gait
    /// walked last, when it is not the metadata's `gait` (empty: the metadata's).
    RecordingSummary summary(const std::string& ended, const std::string& gait = {});

private:
    const SessionMetadata& metadata_;
    bool xsKnown_; ///< X_S is a length: XN_RMS can be computed
    PerformanceAccumulator indexes_;
    std::string parameters_; ///< JSON of the values in force last
    bool any_ = false;
    std::int64_t firstArrival_ns_ = 0;
    std::int64_t lastArrival_ns_ = 0;
};

} // namespace zmp::session
