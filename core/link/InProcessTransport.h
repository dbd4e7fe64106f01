#pragma once
// Two ends of an in-process byte pipe, for the built-in simulator and for tests. Each end is a
// Transport like the others: bytes written at one end arrive at the other on the next turn of
// the receiving end's event loop (queued, so the ends may live in different threads), stamped
// on arrival. Closing an end by hand is the far end "going away": the other end loses its link
// and reconnects when this end is opened again.

#include "link/Transport.h"

#include <memory>
#include <utility>

namespace zmp::link {

class InProcessTransport : public Transport {
    Q_OBJECT
public:
    struct Pair {
        std::unique_ptr<InProcessTransport> first;
        std::unique_ptr<InProcessTransport> second;
    };
    static Pair createPair();

    ~InProcessTransport() override;

    bool write(std::span<const std::uint8_t> bytes) override;
    [[nodiscard]] QString describe() const override;

protected:
    Attempt attemptOpen(QString& error) override;
    void release() override;
    void closingByHand() override;

private:
    struct Shared;
    InProcessTransport(std::shared_ptr<Shared> shared, int index);
    void receive(const QByteArray& bytes);

    std::shared_ptr<Shared> shared_;
    int index_;
};

} // namespace zmp::link
