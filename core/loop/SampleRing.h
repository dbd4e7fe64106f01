#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <stdexcept>

namespace zmp::loop {

/// A single-producer, single-consumer ring of values: the loop thread pushes, one reader (the
/// GUI) pops. push() never blocks and never allocates: when the ring is full the new value is
/// dropped and counted, so the loop is never stalled by a slow reader and no drop is silent.
template <typename T> class SampleRing {
public:
    /// `capacity` is rounded up to a power of two.
    explicit SampleRing(std::size_t capacity)
        : capacity_(roundUp(capacity))
        , mask_(capacity_ - 1)
        , slots_(std::make_unique<T[]>(capacity_)) {}

    SampleRing(const SampleRing&) = delete;
    SampleRing& operator=(const SampleRing&) = delete;

    /// Producer side. Returns false (and counts a drop) when full.
    bool push(const T& value) {
        const std::size_t head = head_.load(std::memory_order_relaxed);
        const std::size_t tail = tail_.load(std::memory_order_acquire);
        if (head - tail >= capacity_) {
            dropped_.fetch_add(1, std::memory_order_relaxed);
            return false;
        }
        slots_[head & mask_] = value;
        head_.store(head + 1, std::memory_order_release);
        pushed_.fetch_add(1, std::memory_order_relaxed);
        return true;
    }

    /// Consumer side. Returns false when empty.
    bool pop(T& out) {
        const std::size_t tail = tail_.load(std::memory_order_relaxed);
        const std::size_t head = head_.load(std::memory_order_acquire);
        if (tail == head) {
            return false;
        }
        out = slots_[tail & mask_];
        tail_.store(tail + 1, std::memory_order_release);
        return true;
    }

    /// Consumer side: calls f(value) for everything queued now; returns how many.
    template <typename F> std::size_t drain(F&& f) {
        std::size_t n = 0;
        T value;
        while (pop(value)) {
            f(value);
            ++n;
        }
        return n;
    }

    std::size_t capacity() const { return capacity_; }
    std::size_t size() const {
        return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
    }
    std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
    std::uint64_t pushed() const { return pushed_.load(std::memory_order_relaxed); }

private:
    static std::size_t roundUp(std::size_t n) {
        if (n == 0 || n > (std::size_t{1} << 40)) {
            throw std::invalid_argument("SampleRing: capacity must be in [1, 2^40]");
        }
        std::size_t c = 1;
        while (c < n) {
            c <<= 1;
        }
        return c;
    }

    const std::size_t capacity_;
    const std::size_t mask_;
    std::unique_ptr<T[]> slots_;
    // Producer and consumer indices on their own cache lines: no false sharing between threads.
    alignas(64) std::atomic<std::size_t> head_{0};
    alignas(64) std::atomic<std::size_t> tail_{0};
    alignas(64) std::atomic<std::uint64_t> dropped_{0};
    std::atomic<std::uint64_t> pushed_{0};
};

} // namespace zmp::loop
