#include "sim/SimServer.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace zmp::sim {

SimServer::SimServer(Simulator& simulator, BytePort& port, const ServerConfig& config)
    : simulator_(simulator)
    , port_(port)
    , config_(config)
    , toConsole_(config.baud, config.transmitBufferBytes)
    , fromConsole_(config.baud) {
    startS_ = wallNow(); // the server's clock starts at 0 with the server
    simulator_.endpoint().setOutput([this](std::span<const std::uint8_t> bytes) {
        if (config_.pace == Pace::Fast) {
            port_.write(bytes);
            return;
        }
        if (const auto due = toConsole_.deliver(bytes.size(), wallNow())) {
            outgoing_.push_back({*due, {bytes.begin(), bytes.end()}});
        } else {
            stats_.bytesOverflowed += bytes.size(); // the line is slower than the traffic
        }
    });
}

double SimServer::wallNow() const {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count() - startS_;
}

void SimServer::release(double now) {
    while (!outgoing_.empty() && outgoing_.front().dueS <= now) {
        port_.write(outgoing_.front().bytes);
        outgoing_.pop_front();
    }
    while (!incoming_.empty() && incoming_.front().dueS <= now) {
        simulator_.write(incoming_.front().bytes);
        incoming_.pop_front();
    }
}

double SimServer::nextRelease() const {
    double next = std::numeric_limits<double>::infinity();
    if (!outgoing_.empty()) {
        next = outgoing_.front().dueS;
    }
    if (!incoming_.empty()) {
        next = std::min(next, incoming_.front().dueS);
    }
    return next;
}

void SimServer::run(const std::atomic<bool>& stop) {
    const double period = simulator_.endpoint().periodS();
    const bool fast = config_.pace == Pace::Fast;
    const BytePort::OnBytes onBytes = [this, fast](std::span<const std::uint8_t> bytes) {
        if (fast) {
            simulator_.write(bytes);
            return;
        }
        // The console's side buffers what it writes: nothing is lost this way, only late.
        incoming_.push_back(
            {*fromConsole_.deliver(bytes.size(), wallNow()), {bytes.begin(), bytes.end()}});
    };
    constexpr double kNever = std::numeric_limits<double>::infinity();
    double nextTick = 0;      // real-time pacing: when the next period is due
    double stallDeadline = 0; // lock-step: when a silent console counts as stalled
    bool stalled = false;
    auto framesSeen = simulator_.endpoint().decoderStats().frames;
    while (!stop.load(std::memory_order_relaxed)) {
        if (config_.durationS > 0 && simulator_.timeS() >= config_.durationS - 1e-9) {
            break;
        }
        const double now = wallNow();
        release(now);
        // Valid frames decoded (in lock-step as they came, in real time as the line let them
        // through): the console is at work, its slot stays its own.
        if (const auto frames = simulator_.endpoint().decoderStats().frames; frames != framesSeen) {
            framesSeen = frames;
            port_.noteValidFrame();
        }
        const bool lockStep = fast && simulator_.endpoint().streaming() && !stalled;
        if (lockStep && simulator_.awaitingAnswer() && now >= stallDeadline) {
            stalled = true;
            ++stats_.stalls;
            continue;
        }
        double due = nextTick;
        if (lockStep) {
            due = simulator_.awaitingAnswer() ? stallDeadline : now;
        }
        if (now >= due && !(lockStep && simulator_.awaitingAnswer())) {
            simulator_.runPeriod();
            ++stats_.periods;
            // Where a late period's time went: in the simulation, or waiting to be scheduled.
            stats_.slowestPeriodS = std::max(stats_.slowestPeriodS, wallNow() - now);
            if (!fast) {
                stats_.latestStartS = std::max(stats_.latestStartS, now - nextTick);
            }
            if (fast) {
                stallDeadline = now + config_.stallTimeoutS;
                nextTick = now + period;
            } else if (now - nextTick > period) {
                ++stats_.overruns; // the machine fell behind: start the cadence again from now
                nextTick = now + period;
            } else {
                nextTick += period;
            }
            continue;
        }
        const double until = std::min(due, fast ? kNever : nextRelease());
        const bool wasAwaiting = simulator_.awaitingAnswer();
        if (port_.wait(until - now, onBytes)) {
            simulator_.endpoint().announce(); // a console opened the line: say who we are
        }
        if (stalled && wasAwaiting && !simulator_.awaitingAnswer()) {
            stalled = false; // the console answers again: back in lock-step
        }
    }
    stats_.wallS = wallNow();
}

} // namespace zmp::sim
