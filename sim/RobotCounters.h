#pragma once
// The robot side's counters of what came from the console, in the words zmp-robot-sim and
// zmp-avr-board both print at their end (and tests read): one home for that line.

#include "link/Authenticator.h"
#include "link/Decoder.h"

#include <string>

namespace zmp::sim {

/// "from the console N frames, N CRC failures, N framing errors, N sequence gaps, not
/// authentic: N bad tags, N replayed, N stale, N of another session, N untagged, N tagged
/// without a key".
std::string describeFromConsole(const link::DecoderStats& decoder, const link::AuthStats& auth);

} // namespace zmp::sim
