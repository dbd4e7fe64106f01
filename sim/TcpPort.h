#pragma once
// A TCP port for the console to connect to as it would to a Wi-Fi serial bridge (raw bytes,
// ser2net-style). One console at a time: a second connection is closed at once, unless the
// first has sent no valid frame for the idle time; then the newcomer replaces it (a client
// that connects and says nothing must not hold the only slot forever).

#include "sim/BytePort.h"

#include <chrono>
#include <string>

namespace zmp::sim {

class TcpPort : public BytePort {
public:
    /// Listens on `bindAddress` (IPv4, loopback by default) and `port` (0: any free port, see
    /// address()). Throws PortError.
    explicit TcpPort(int port, const std::string& bindAddress = "127.0.0.1",
                     double idleReplaceS = kIdleReplaceS);
    /// The default idle time after which a newcomer replaces a silent console (*our choice*:
    /// the robot's watchdog holds after 0.5 s of silence; a console at work sends every
    /// period, 10 ms).
    static constexpr double kIdleReplaceS = 3.0;
    ~TcpPort() override;
    TcpPort(const TcpPort&) = delete;
    TcpPort& operator=(const TcpPort&) = delete;

    bool wait(double timeoutS, const OnBytes& onBytes) override;
    void write(std::span<const std::uint8_t> bytes) override;
    bool connected() const override { return client_ >= 0; }
    /// "ADDRESS:PORT", the port the system gave when 0 was asked.
    std::string address() const override;
    int port() const { return port_; }
    /// The port listens on a loopback address only (127.0.0.0/8): no other machine reaches it.
    bool loopbackOnly() const { return loopback_; }
    void noteValidFrame() override { lastValid_ = Clock::now(); }

private:
    using Clock = std::chrono::steady_clock;
    bool accept();
    void disconnect();
    void readAll(const OnBytes& onBytes);

    int listener_ = -1;
    int client_ = -1;
    std::string bindAddress_;
    int port_ = 0;
    bool loopback_ = true;
    Clock::duration idleReplace_;
    Clock::time_point lastValid_{}; ///< the client's last valid frame, or its connection
};

} // namespace zmp::sim
