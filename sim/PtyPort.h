#pragma once
// A pseudo-terminal for the console to open as it would the robot's serial port
// (docs/simulator.md, "Serving"). The slave side is set raw once, at the chosen baud rate, and
// closed again: the master then reports a hang-up until a console opens it, which is how the
// robot knows a console is there (and does not spin on the hang-up meanwhile).

#include "sim/BytePort.h"

#include <filesystem>
#include <string>

namespace zmp::sim {

class PtyPort : public BytePort {
public:
    /// Opens the pseudo-terminal; with `link`, a symlink of that name points at its slave (an
    /// existing symlink there is replaced; any other file is refused). Throws PortError.
    PtyPort(int baud, const std::filesystem::path& link = {});
    ~PtyPort() override;
    PtyPort(const PtyPort&) = delete;
    PtyPort& operator=(const PtyPort&) = delete;

    bool wait(double timeoutS, const OnBytes& onBytes) override;
    void write(std::span<const std::uint8_t> bytes) override;
    bool connected() const override { return connected_; }
    /// The slave's path, e.g. /dev/pts/3.
    std::string address() const override { return slavePath_; }
    const std::filesystem::path& link() const { return link_; }

private:
    /// Looks at the master without waiting; true when a console just opened the slave.
    bool refresh();
    void readAll(const OnBytes& onBytes);

    int master_ = -1;
    std::string slavePath_;
    std::filesystem::path link_;
    bool connected_ = false;
};

} // namespace zmp::sim
