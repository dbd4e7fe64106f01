#pragma once
// Which CRC-valid frames can be the robot's (docs/protocol.md, "Plausibility window"): a frame
// whose sequence number or robot time cannot follow the robot's last accepted frame is
// rejected and counted by reason, never acted on. The CRC only says a frame was not corrupted
// on the way; anyone on a shared (radio) channel can send one. This is no authentication (a
// spoofer who copies the next sequence number and time passes): it keeps one far-off frame
// from ending a walk as "fell" or jumping the gait clock.
//
// Plain C++ without a clock of its own: every rule is in the robot's own terms (its sequence
// numbers and its clock against the period it announced), so the verdict does not depend on
// how fast the console's machine runs.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string_view>

namespace zmp::link {

enum class Rejection : std::uint8_t {
    OutOfSequence, ///< sequence number not 1..kMaxSequenceAdvance ahead of the last accepted
    OutOfWindow,   ///< robot time not where the sequence and the period put it
};

/// The reason's key in machine-readable output ("out_of_sequence", "out_of_window").
std::string_view key(Rejection reason);

/// Rejections counted by reason; `reanchors` counts runs of consistent frames adopted.
/// `missing` and `rewinds` are the robot's sequence as the accepted frames show it (the
/// decoder's own seq_gaps and seq_rewinds count every CRC-valid frame, a spoofer's too).
struct PlausibilityStats {
    std::uint32_t outOfSequence = 0;
    std::uint32_t outOfWindow = 0;
    std::uint32_t reanchors = 0;
    /// Sequence numbers skipped between accepted frames: frames of the robot's lost on the way.
    std::uint32_t missing = 0;
    /// Re-anchors onto a run behind the last accepted frame (a robot that restarted).
    std::uint32_t rewinds = 0;
};

class PlausibilityWindow {
public:
    /// A frame may be at most this many sequence numbers ahead of the last accepted one
    /// (frames lost in between: 0.5 s at 100 Hz).
    static constexpr int kMaxSequenceAdvance = 50;
    /// This many consecutive rejected frames consistent with each other, while nothing was
    /// accepted, are a robot that restarted or resynchronised without a HELLO: adopted.
    static constexpr int kReanchorRun = 5;

    /// A robot HELLO (seq `helloSeq`) starts the window: the next frames follow it, the first
    /// sensor frame after it sets the robot time. `period` is the one the HELLO announced.
    void anchor(std::uint16_t helloSeq, std::chrono::microseconds period);
    /// No robot (closed, refused): every frame is let through to the handshake's own rules.
    void clear();
    [[nodiscard]] bool anchored() const { return anchored_; }

    /// The verdict on a CRC-valid frame: nothing when it is accepted (the window then moves
    /// to it), else why it was rejected. `robotTimeUs` only for sensor frames.
    std::optional<Rejection> check(std::uint16_t seq, std::optional<std::uint32_t> robotTimeUs);

    [[nodiscard]] const PlausibilityStats& stats() const { return stats_; }

private:
    /// Where the last frame of a chain was: its sequence, and its last sensor frame's.
    struct Position {
        std::uint16_t seq = 0;
        std::optional<std::uint16_t> sensorSeq;
        std::optional<std::uint32_t> robotTimeUs;
    };
    std::optional<Rejection> follows(const Position& from, std::uint16_t seq,
                                     std::optional<std::uint32_t> robotTimeUs) const;
    static void advance(Position& p, std::uint16_t seq, std::optional<std::uint32_t> robotTimeUs);

    bool anchored_ = false;
    std::int64_t periodUs_ = 10000;
    Position accepted_;
    /// The rejected frames that follow each other since the last accepted frame.
    std::optional<Position> candidate_;
    int candidateRun_ = 0;
    PlausibilityStats stats_;
};

} // namespace zmp::link
