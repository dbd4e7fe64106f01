#include "session/ReplayCursor.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace zmp::session {

ReplayCursor::ReplayCursor(SessionReader& reader, std::size_t pageSamples)
    : reader_(reader)
    , pageSamples_(std::max<std::size_t>(pageSamples, 16))
    , clock_(reader)
    , span_(reader.sampleSpan()) {
    if (span_) {
        page_ = reader_.samplesAfter(std::nullopt, pageSamples_);
        index_ = 0;
        position_s_ = start_s();
    }
}

const LoopSample* ReplayCursor::current() const {
    if (index_ < 0 || page_.empty()) {
        return nullptr;
    }
    return &page_[static_cast<std::size_t>(index_)].sample;
}

void ReplayCursor::loadAround(const KeyedSample& at) {
    // A seek reads a short page (a quarter behind for stepping back, the rest ahead): reading
    // the rows is what a seek costs, and playing on reads whole pages as it needs them.
    const std::size_t size = std::min(pageSamples_, kSeekPageSamples);
    std::vector<KeyedSample> page = reader_.samplesBefore(at.key, size / 4);
    index_ = static_cast<std::ptrdiff_t>(page.size());
    page.push_back(at);
    std::vector<KeyedSample> ahead = reader_.samplesAfter(at.key, size - page.size());
    page.insert(page.end(), std::make_move_iterator(ahead.begin()),
                std::make_move_iterator(ahead.end()));
    page_ = std::move(page);
}

void ReplayCursor::seek(double t_s) {
    if (!span_ || !std::isfinite(t_s)) {
        return;
    }
    position_s_ = std::clamp(t_s, start_s(), end_s());
    const auto placeInPage = [this] {
        const auto after = std::upper_bound(
            page_.begin(), page_.end(), position_s_,
            [this](double v, const KeyedSample& k) { return v < clock_.timeOf(k); });
        index_ = (after - page_.begin()) - 1; // -1: before page_.front()
    };
    // Within the page in hand: no query.
    if (!page_.empty() && timeAt(0) <= position_s_ && position_s_ < timeAt(page_.size() - 1)) {
        placeInPage();
        return;
    }
    if (const auto at = clock_.sampleAtOrBefore(position_s_)) {
        loadAround(*at);
        // Samples of one arrival time are ordered by recording, not by stamp: the page settles it.
        placeInPage();
        if (index_ < 0) {
            index_ = 0;
        }
    } else { // before the first sample (cannot be after clamping, but a file may change)
        page_ = reader_.samplesAfter(std::nullopt, pageSamples_);
        index_ = -1;
    }
}

bool ReplayCursor::ensureNext() {
    if (static_cast<std::size_t>(index_ + 1) < page_.size()) {
        return true;
    }
    if (page_.empty()) {
        return false;
    }
    // The page is used up: the current sample and the next page after it.
    KeyedSample last = page_.back();
    std::vector<KeyedSample> next = reader_.samplesAfter(last.key, pageSamples_ - 1);
    if (next.empty()) {
        return false;
    }
    page_.clear();
    page_.push_back(std::move(last));
    page_.insert(page_.end(), std::make_move_iterator(next.begin()),
                 std::make_move_iterator(next.end()));
    index_ = 0;
    return true;
}

bool ReplayCursor::ensurePrevious() {
    if (index_ > 0) {
        return true;
    }
    if (index_ < 0 || page_.empty()) {
        return false;
    }
    std::vector<KeyedSample> before = reader_.samplesBefore(page_.front().key, pageSamples_ / 2);
    if (before.empty()) {
        return false;
    }
    // Keep what follows the current sample up to the page's size.
    const std::size_t keep = std::min(page_.size(), pageSamples_ - before.size());
    index_ = static_cast<std::ptrdiff_t>(before.size());
    before.insert(before.end(), std::make_move_iterator(page_.begin()),
                  std::make_move_iterator(page_.begin() + static_cast<std::ptrdiff_t>(keep)));
    page_ = std::move(before);
    return true;
}

void ReplayCursor::advanceTo(double t_s, const std::function<void(const LoopSample&)>& f) {
    if (!span_ || !std::isfinite(t_s) || t_s < position_s_) {
        return;
    }
    position_s_ = std::min(t_s, end_s());
    while (ensureNext() && timeAt(static_cast<std::size_t>(index_ + 1)) <= position_s_) {
        ++index_;
        f(page_[static_cast<std::size_t>(index_)].sample);
    }
}

bool ReplayCursor::stepForward() {
    if (!span_ || !ensureNext()) {
        return false;
    }
    ++index_;
    position_s_ = timeAt(static_cast<std::size_t>(index_));
    return true;
}

bool ReplayCursor::stepBack() {
    if (!span_ || !ensurePrevious()) {
        return false;
    }
    --index_;
    position_s_ = timeAt(static_cast<std::size_t>(index_));
    return true;
}

std::vector<LoopSample> ReplayCursor::history(double window_s, std::size_t limit) const {
    std::vector<LoopSample> out;
    const LoopSample* now = current();
    if (!now || limit == 0) {
        return out;
    }
    const double from = timeAt(static_cast<std::size_t>(index_)) - std::max(window_s, 0.0);
    const SampleKey key = page_[static_cast<std::size_t>(index_)].key;
    std::vector<KeyedSample> before = reader_.samplesBefore(key, limit - 1);
    out.reserve(before.size() + 1);
    for (KeyedSample& k : before) {
        if (clock_.timeOf(k) >= from) {
            out.push_back(std::move(k.sample));
        }
    }
    out.push_back(*now);
    return out;
}

} // namespace zmp::session
