#include "link/InProcessTransport.h"

#include "link/MonotonicClock.h"

#include <QMetaObject>

#include <array>
#include <mutex>

namespace zmp::link {

// What both ends share; the mutex guards the pointers (ends may live in different threads).
struct InProcessTransport::Shared {
    std::mutex mutex;
    std::array<InProcessTransport*, 2> ends{nullptr, nullptr};
    std::array<bool, 2> away{false, false}; ///< closed by hand: the far end cannot (re)open
};

InProcessTransport::Pair InProcessTransport::createPair() {
    auto shared = std::make_shared<Shared>();
    Pair pair{std::unique_ptr<InProcessTransport>(new InProcessTransport(shared, 0)),
              std::unique_ptr<InProcessTransport>(new InProcessTransport(shared, 1))};
    shared->ends = {pair.first.get(), pair.second.get()};
    return pair;
}

InProcessTransport::InProcessTransport(std::shared_ptr<Shared> shared, int index)
    : shared_(std::move(shared))
    , index_(index) {}

InProcessTransport::~InProcessTransport() {
    InProcessTransport* peer = nullptr;
    {
        const std::lock_guard lock(shared_->mutex);
        shared_->ends[static_cast<std::size_t>(index_)] = nullptr;
        shared_->away[static_cast<std::size_t>(index_)] = true;
        peer = shared_->ends[static_cast<std::size_t>(1 - index_)];
        if (peer != nullptr) {
            QMetaObject::invokeMethod(
                peer, [peer] { peer->connectionLost(tr("the other end was destroyed")); },
                Qt::QueuedConnection);
        }
    }
}

QString InProcessTransport::describe() const {
    return tr("in-process end %1").arg(index_);
}

Transport::Attempt InProcessTransport::attemptOpen(QString& error) {
    const std::lock_guard lock(shared_->mutex);
    const auto peer = static_cast<std::size_t>(1 - index_);
    if (shared_->ends[peer] == nullptr || shared_->away[peer]) {
        error = tr("the other end is closed");
        return Attempt::Failed;
    }
    shared_->away[static_cast<std::size_t>(index_)] = false;
    return Attempt::Opened;
}

void InProcessTransport::release() {
    // Nothing to let go of: the pipe is the pair's shared state.
}

void InProcessTransport::closingByHand() {
    const std::lock_guard lock(shared_->mutex);
    shared_->away[static_cast<std::size_t>(index_)] = true;
    InProcessTransport* peer = shared_->ends[static_cast<std::size_t>(1 - index_)];
    if (peer != nullptr && state() == State::Open) {
        QMetaObject::invokeMethod(
            peer, [peer] { peer->connectionLost(tr("the other end closed")); },
            Qt::QueuedConnection);
    }
}

bool InProcessTransport::write(std::span<const std::uint8_t> bytes) {
    if (!isOpen()) {
        return false;
    }
    const QByteArray copy(reinterpret_cast<const char*>(bytes.data()),
                          static_cast<qsizetype>(bytes.size()));
    const std::lock_guard lock(shared_->mutex);
    InProcessTransport* peer = shared_->ends[static_cast<std::size_t>(1 - index_)];
    if (peer != nullptr) {
        // Posted under the lock: the peer cannot be destroyed in between, and Qt drops the
        // event if it is destroyed before it runs.
        QMetaObject::invokeMethod(
            peer, [peer, copy] { peer->receive(copy); }, Qt::QueuedConnection);
    }
    return true;
}

void InProcessTransport::receive(const QByteArray& bytes) {
    if (isOpen()) {
        deliver(bytes, monotonicNs());
    }
}

} // namespace zmp::link
