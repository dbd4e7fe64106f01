#pragma once

#include "session/LoopSample.h"

#include <optional>
#include <string_view>

namespace zmp::session {

/// The support phase's one text encoding, for every table that carries it: the samples table
/// and `zmpctl session export` write its code (SupportPhase's value: 0 single, 1 double);
/// `zmpctl reference` writes its name (gait::phaseName: "single", "double"). Readers of such
/// tables (`zmpctl estimate`) take either, so that one command's output is the next one's input.
inline constexpr std::string_view supportPhaseName(SupportPhase phase) {
    return phase == SupportPhase::Single ? "single" : "double";
}

static_assert(static_cast<int>(SupportPhase::Single) == 0 &&
                  static_cast<int>(SupportPhase::Double) == 1,
              "the codes below are SupportPhase's values");

/// The phase a cell names, by code ("0", "1") or by name ("single", "double"); none otherwise.
inline std::optional<SupportPhase> supportPhaseFromText(std::string_view text) {
    if (text == "0" || text == supportPhaseName(SupportPhase::Single)) {
        return SupportPhase::Single;
    }
    if (text == "1" || text == supportPhaseName(SupportPhase::Double)) {
        return SupportPhase::Double;
    }
    return std::nullopt;
}

} // namespace zmp::session
