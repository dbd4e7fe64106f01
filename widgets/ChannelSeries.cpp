#include "widgets/ChannelSeries.h"

#include <algorithm>

namespace zmp::widgets {

ChannelSeries::ChannelSeries(const SampleHistory& history, Channel channel, bool normalised)
    : history_(history)
    , channel_(std::move(channel)) {
    setNormalised(normalised);
    setTimeWindow(-1e300, 1e300);
}

void ChannelSeries::setNormalised(bool normalised) {
    scale_ = normalised ? 1.0 / channel_.normaliser : channel_.physicalScale;
    boundsRevision_ = ~std::uint64_t{0};
}

void ChannelSeries::setTimeWindow(double t0, double t1) {
    if (t0 == t0_ && t1 == t1_)
        return;
    t0_ = t0;
    t1_ = t1;
    rangeRevision_ = ~std::uint64_t{0};
    boundsRevision_ = ~std::uint64_t{0};
}

void ChannelSeries::follow() const {
    const std::uint64_t first = history_.firstNumber();
    const std::uint64_t end = first + history_.size();
    if (first < cachedFirst_ || first > cachedFirst_ + values_.size()) {
        values_.clear(); // cleared, or trimmed past everything cached
        cachedFirst_ = first;
    }
    while (cachedFirst_ < first) {
        values_.pop_front();
        ++cachedFirst_;
    }
    for (std::uint64_t n = cachedFirst_ + values_.size(); n < end; ++n) {
        values_.push_back(channel_.si(history_.at(static_cast<std::size_t>(n - first))));
    }
}

void ChannelSeries::update() const {
    // The history's indices move when it trims its oldest samples: look the window up again
    // whenever it changed (two binary searches).
    if (rangeRevision_ == history_.revision())
        return;
    rangeRevision_ = history_.revision();
    follow();
    const auto [first, last] = history_.range(t0_, t1_);
    first_ = first;
    count_ = last - first;
}

size_t ChannelSeries::size() const {
    update();
    return count_;
}

QPointF ChannelSeries::sample(size_t i) const {
    update();
    if (history_.empty())
        return {};
    const std::size_t k = std::min(first_ + i, history_.size() - 1);
    return {history_.time(k), scale_ * values_[k]};
}

QRectF ChannelSeries::boundingRect() const {
    // Asked for on every fit of the axes: recompute only when the history or window changed.
    if (boundsRevision_ == history_.revision())
        return bounds_;
    boundsRevision_ = history_.revision();
    const size_t n = size();
    if (n == 0) {
        bounds_ = QRectF(1.0, 1.0, -2.0, -2.0); // invalid: Qwt ignores it
        return bounds_;
    }
    // One pass over the window's values, in SI; scaled once (the scale may be negative).
    const auto begin = values_.cbegin() + static_cast<std::ptrdiff_t>(first_);
    const auto [lo, hi] = std::minmax_element(begin, begin + static_cast<std::ptrdiff_t>(n));
    const double y0 = std::min(scale_ * *lo, scale_ * *hi);
    const double y1 = std::max(scale_ * *lo, scale_ * *hi);
    const double x0 = sample(0).x();
    bounds_ = QRectF(x0, y0, sample(n - 1).x() - x0, y1 - y0);
    return bounds_;
}

} // namespace zmp::widgets
