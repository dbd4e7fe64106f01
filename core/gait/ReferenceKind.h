#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace zmp::gait {

/// The four X_ZMP references the console offers (paper, section III; docs/reference.md).
enum class ReferenceKind {
    Fixed,    ///< the ZMP held at the support foot's centre: eqs. 7-8 with H = 0
    Kurt,     ///< Kurt's moving ZMP, heel to toe, symmetric about the foot's centre (eq. 2)
    Shifted,  ///< Kurt's reference moved forward by alpha*B (eqs. 4-5)
    Proposed, ///< shifted by alpha*B*H and scaled by H(T_s) (eqs. 7-8)
};

inline constexpr std::array kReferenceKinds{ReferenceKind::Fixed, ReferenceKind::Kurt,
                                            ReferenceKind::Shifted, ReferenceKind::Proposed};

/// "fixed", "kurt", "shifted" or "proposed".
std::string_view toString(ReferenceKind kind);

/// The kind named by `text` (exactly one of the names toString gives), nullopt otherwise.
std::optional<ReferenceKind> referenceKindFromString(std::string_view text);

} // namespace zmp::gait
