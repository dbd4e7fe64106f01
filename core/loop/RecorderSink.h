#pragma once

#include "loop/BalanceLoop.h"
#include "session/Recorder.h"

namespace zmp::loop {

/// The loop's output into a session recorder (thread-safe, non-blocking, never dropping).
class RecorderSink final : public LoopSink {
public:
    explicit RecorderSink(session::Recorder& recorder)
        : recorder_(recorder) {}
    void record(const session::LoopSample& sample) override { recorder_.record(sample); }
    void record(const session::SessionEvent& event) override { recorder_.record(event); }
    void record(const session::ParameterSetRecord& parameters) override {
        recorder_.record(parameters);
    }

private:
    session::Recorder& recorder_;
};

} // namespace zmp::loop
