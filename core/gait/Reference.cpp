#include "gait/Reference.h"

namespace zmp::gait {
namespace {

std::variant<ClosedFormReference, SeriesReference> evaluatorFor(const ReferenceParameters& p) {
    const ReferenceShape shape = shapeOf(p);
    if (p.terms == 0) {
        return ClosedFormReference(shape);
    }
    return SeriesReference(shape, p.terms);
}

} // namespace

Reference::Reference(const ReferenceParameters& p, Side footZero)
    : parameters_(p)
    , warnings_(requireValid(p))
    , clock_(p, footZero)
    , evaluator_(evaluatorFor(p)) {}

Reference::Point Reference::at(double t) const {
    Point point{};
    point.gait = clock_.at(t);
    if (const auto* closed = std::get_if<ClosedFormReference>(&evaluator_)) {
        point.world = closed->at(point.gait);
    } else {
        point.world = std::get<SeriesReference>(evaluator_).at(t);
    }
    const double centre = static_cast<double>(point.gait.supportFoot) * parameters_.stepLength;
    point.foot = {point.world.zmp - centre, point.world.com - centre};
    return point;
}

} // namespace zmp::gait
