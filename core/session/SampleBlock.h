#pragma once

#include "session/LoopSample.h"

#include <cstddef>
#include <memory>

namespace zmp::session {

/// A run of samples in a 2 MiB region of memory of its own, mapped aligned and offered to the
/// kernel as one transparent huge page (madvise) where it has them: filling it costs one page
/// fault rather than 512 (in the recorder's benchmark the faults of a growing queue were a
/// quarter of the CPU a sample cost). Fixed capacity: never reallocated, so what it holds never
/// moves. Move-only; RecordQueue's.
class SampleBlock {
public:
    static constexpr std::size_t kBytes = std::size_t{2} << 20;
    static constexpr std::size_t kCapacity = kBytes / sizeof(LoopSample);

    /// Maps the region (std::bad_alloc when the system has no memory for it).
    SampleBlock();
    ~SampleBlock();
    SampleBlock(SampleBlock&& other) noexcept;
    SampleBlock& operator=(SampleBlock&& other) noexcept;
    SampleBlock(const SampleBlock&) = delete;
    SampleBlock& operator=(const SampleBlock&) = delete;

    std::size_t size() const { return size_; }
    bool full() const { return size_ == kCapacity; }
    /// Appends a copy; the block must not be full. Inline: the loop's thread calls it per sample.
    void push(const LoopSample& sample) {
        std::construct_at(rows_ + size_, sample);
        ++size_;
    }
    /// Touches every page of the block, so that filling it later faults no page in (on the
    /// loop's thread, which should never wait for the kernel's page handling).
    void prefault();
    /// Forgets the samples; the memory stays mapped for the next ones.
    void clear() { size_ = 0; }

    const LoopSample* begin() const { return rows_; }
    const LoopSample* end() const { return rows_ + size_; }
    const LoopSample* data() const { return rows_; }

private:
    LoopSample* rows_ = nullptr;
    std::size_t size_ = 0;
};

} // namespace zmp::session
