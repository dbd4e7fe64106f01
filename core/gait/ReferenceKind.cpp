#include "gait/ReferenceKind.h"

namespace zmp::gait {

std::string_view toString(ReferenceKind kind) {
    switch (kind) {
    case ReferenceKind::Fixed:
        return "fixed";
    case ReferenceKind::Kurt:
        return "kurt";
    case ReferenceKind::Shifted:
        return "shifted";
    case ReferenceKind::Proposed:
        return "proposed";
    }
    return "unknown";
}

std::optional<ReferenceKind> referenceKindFromString(std::string_view text) {
    for (const ReferenceKind kind : kReferenceKinds) {
        if (toString(kind) == text) {
            return kind;
        }
    }
    return std::nullopt;
}

} // namespace zmp::gait
