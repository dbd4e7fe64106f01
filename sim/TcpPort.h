#pragma once
// A TCP port for the console to connect to as it would to a Wi-Fi serial bridge (raw bytes,
// ser2net-style). One console at a time: a second connection is closed at once.

#include "sim/BytePort.h"

#include <string>

namespace zmp::sim {

class TcpPort : public BytePort {
public:
    /// Listens on `bindAddress` (IPv4, loopback by default) and `port` (0: any free port, see
    /// address()). Throws PortError.
    explicit TcpPort(int port, const std::string& bindAddress = "127.0.0.1");
    ~TcpPort() override;
    TcpPort(const TcpPort&) = delete;
    TcpPort& operator=(const TcpPort&) = delete;

    bool wait(double timeoutS, const OnBytes& onBytes) override;
    void write(std::span<const std::uint8_t> bytes) override;
    bool connected() const override { return client_ >= 0; }
    /// "ADDRESS:PORT", the port the system gave when 0 was asked.
    std::string address() const override;
    int port() const { return port_; }

private:
    bool accept();
    void disconnect();
    void readAll(const OnBytes& onBytes);

    int listener_ = -1;
    int client_ = -1;
    std::string bindAddress_;
    int port_ = 0;
};

} // namespace zmp::sim
