#include "session/SessionEstimates.h"

#include "session/SessionError.h"
#include "session/SessionReader.h"

#include <stdexcept>

namespace zmp::session {

SessionEstimates SessionEstimates::of(const std::vector<std::string>& paths) {
    SessionEstimates set;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        if (i < kMaxSessions) {
            set.add(paths[i]);
        } else {
            set.entries_.push_back(
                {paths[i], std::nullopt,
                 "left out: at most " + std::to_string(kMaxSessions) + " sessions at once"});
        }
    }
    return set;
}

void SessionEstimates::add(const std::string& path) {
    Entry entry{path, std::nullopt, {}};
    try {
        SessionReader reader(path);
        SessionEstimate e = estimateRecordedWalk(reader);
        pool_.add(e.swing, e.sensorX_m);
        pooledAny_ = true;
        e.swing.samples = {}; // pooled: the memory goes back (thousands of files)
        entry.result = std::move(e);
    } catch (const UnknownSensorReach& e) {
        entry.error = std::string(e.what()) + ": X_S, the sensors' reach, is unknown";
    } catch (const SessionError& e) {
        entry.error = e.what();
    } catch (const std::invalid_argument& e) { // EstimationError, gait::ParameterError
        entry.error = e.what();
    }
    entries_.push_back(std::move(entry));
}

std::vector<const SessionEstimate*> SessionEstimates::results() const {
    std::vector<const SessionEstimate*> out;
    for (const Entry& e : entries_) {
        if (e.result) {
            out.push_back(&*e.result);
        }
    }
    return out;
}

std::optional<estimation::SwingEstimate> SessionEstimates::pooled() const {
    if (!pooledAny_) {
        return std::nullopt;
    }
    return pool_.estimate(); // every session pooled has a sample: this does not throw
}

} // namespace zmp::session
