#include "link/PlausibilityWindow.h"

namespace zmp::link {

std::string_view key(Rejection reason) {
    switch (reason) {
    case Rejection::OutOfSequence:
        return "out_of_sequence";
    case Rejection::OutOfWindow:
        return "out_of_window";
    }
    return "rejected";
}

void PlausibilityWindow::anchor(std::uint16_t helloSeq, std::chrono::microseconds period) {
    anchored_ = true;
    periodUs_ = period.count() > 0 ? period.count() : periodUs_;
    accepted_ = Position{helloSeq, std::nullopt, std::nullopt};
    candidate_.reset();
    candidateRun_ = 0;
}

void PlausibilityWindow::clear() {
    anchored_ = false;
    candidate_.reset();
    candidateRun_ = 0;
}

std::optional<Rejection>
PlausibilityWindow::follows(const Position& from, std::uint16_t seq,
                            std::optional<std::uint32_t> robotTimeUs) const {
    // Sequence numbers count modulo 2^16 (docs/protocol.md, "Sequence numbers").
    const int advance = static_cast<std::uint16_t>(seq - from.seq);
    if (advance < 1 || advance > kMaxSequenceAdvance) {
        return Rejection::OutOfSequence;
    }
    if (!robotTimeUs || !from.robotTimeUs || !from.sensorSeq) {
        return std::nullopt;
    }
    // The robot sends one sensor frame per period, sampled at the period's start: n sequence
    // numbers after its last sensor frame, at least one and at most n periods have passed on
    // its clock (the others may have been heartbeats or error reports). Half a period either
    // way for a board's timer jitter. The clock wraps modulo 2^32 us.
    const std::int64_t sinceSensor = static_cast<std::uint16_t>(seq - *from.sensorSeq);
    const std::int64_t elapsedUs =
        static_cast<std::int32_t>(static_cast<std::uint32_t>(*robotTimeUs - *from.robotTimeUs));
    if (elapsedUs < periodUs_ / 2 || elapsedUs > sinceSensor * periodUs_ + periodUs_ / 2) {
        return Rejection::OutOfWindow;
    }
    return std::nullopt;
}

void PlausibilityWindow::advance(Position& p, std::uint16_t seq,
                                 std::optional<std::uint32_t> robotTimeUs) {
    p.seq = seq;
    if (robotTimeUs) {
        p.sensorSeq = seq;
        p.robotTimeUs = robotTimeUs;
    }
}

std::optional<Rejection> PlausibilityWindow::check(std::uint16_t seq,
                                                   std::optional<std::uint32_t> robotTimeUs) {
    if (!anchored_) {
        return std::nullopt;
    }
    const auto verdict = follows(accepted_, seq, robotTimeUs);
    if (!verdict) {
        stats_.missing += static_cast<std::uint16_t>(seq - accepted_.seq) - 1u;
        advance(accepted_, seq, robotTimeUs);
        candidate_.reset(); // the robot is still there: no run of others may take over
        candidateRun_ = 0;
        return std::nullopt;
    }
    // Rejected. A run of rejected frames that follow each other, with nothing accepted
    // meanwhile, is the robot itself after a restart without HELLO or a long outage: the
    // run's last frame becomes the window's anchor, so a genuine robot is never locked out.
    if (candidate_ && !follows(*candidate_, seq, robotTimeUs)) {
        ++candidateRun_;
        advance(*candidate_, seq, robotTimeUs);
    } else {
        candidate_ = Position{seq, std::nullopt, std::nullopt};
        advance(*candidate_, seq, robotTimeUs);
        candidateRun_ = 1;
    }
    if (candidateRun_ >= kReanchorRun) {
        // The run's first frame is kReanchorRun - 1 numbers before its last, give or take the
        // frames lost inside it: what lies between the last accepted frame and the run, forward,
        // was lost; a run behind it is a robot that started counting again.
        const auto ahead = static_cast<std::uint16_t>(candidate_->seq - accepted_.seq);
        if (ahead < 0x8000u) {
            stats_.missing += ahead > kReanchorRun ? ahead - kReanchorRun : 0u;
        } else {
            ++stats_.rewinds;
        }
        accepted_ = *candidate_;
        candidate_.reset();
        candidateRun_ = 0;
        ++stats_.reanchors;
        return std::nullopt;
    }
    if (*verdict == Rejection::OutOfSequence) {
        ++stats_.outOfSequence;
    } else {
        ++stats_.outOfWindow;
    }
    return verdict;
}

} // namespace zmp::link
