#include "sim/RobotCounters.h"

#include <cstdio>

namespace zmp::sim {

std::string describeFromConsole(const link::DecoderStats& d, const link::AuthStats& a) {
    char line[400];
    std::snprintf(line, sizeof line,
                  "from the console %u frames, %u CRC failures, %u framing errors, %u sequence "
                  "gaps, not authentic: %u bad tags, %u replayed, %u stale, %u of another "
                  "session, %u untagged, %u tagged without a key",
                  d.frames, d.crcFailures, d.framingErrors, d.seqGaps, a.badMac, a.replayed,
                  a.stale, a.otherSession, a.untagged, a.noKey);
    return line;
}

} // namespace zmp::sim
