#include "session/SampleBlock.h"

#include <sys/mman.h>

#include <cstdint>
#include <new>
#include <type_traits>
#include <utility>

namespace zmp::session {

// Copied into raw mapped memory and never destroyed one by one.
static_assert(std::is_trivially_copyable_v<LoopSample>);
static_assert(std::is_trivially_destructible_v<LoopSample>);

namespace {

// kBytes aligned to kBytes, so that the kernel can back it with one huge page: twice as much
// is mapped and the ends beyond the aligned middle are given back.
void* mapAligned(std::size_t bytes) {
    void* mapped =
        mmap(nullptr, 2 * bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED) {
        throw std::bad_alloc();
    }
    const auto start = reinterpret_cast<std::uintptr_t>(mapped);
    const std::uintptr_t aligned = (start + bytes - 1) / bytes * bytes;
    if (aligned > start) {
        munmap(mapped, aligned - start);
    }
    const std::uintptr_t tail = start + 2 * bytes - (aligned + bytes);
    if (tail > 0) {
        munmap(reinterpret_cast<void*>(aligned + bytes), tail);
    }
    void* block = reinterpret_cast<void*>(aligned);
#ifdef MADV_HUGEPAGE
    madvise(block, bytes, MADV_HUGEPAGE); // a hint: without huge pages it is small ones
#endif
    return block;
}

} // namespace

SampleBlock::SampleBlock()
    : rows_(static_cast<LoopSample*>(mapAligned(kBytes))) {}

void SampleBlock::prefault() {
    constexpr std::size_t kPage = 4096; // the smallest page: a huge one is touched many times
    auto* bytes = reinterpret_cast<volatile unsigned char*>(rows_);
    for (std::size_t offset = 0; offset < kBytes; offset += kPage) {
        bytes[offset] = 0;
    }
}

SampleBlock::~SampleBlock() {
    if (rows_) {
        munmap(rows_, kBytes);
    }
}

SampleBlock::SampleBlock(SampleBlock&& other) noexcept
    : rows_(std::exchange(other.rows_, nullptr))
    , size_(std::exchange(other.size_, 0)) {}

SampleBlock& SampleBlock::operator=(SampleBlock&& other) noexcept {
    if (this != &other) {
        if (rows_) {
            munmap(rows_, kBytes);
        }
        rows_ = std::exchange(other.rows_, nullptr);
        size_ = std::exchange(other.size_, 0);
    }
    return *this;
}

} // namespace zmp::session
