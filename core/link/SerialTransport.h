#pragma once
// Serial link through QSerialPort (docs/reliability.md, "Serial").
//
// - Any baud rate; 8N1, no flow control.
// - The kernel's low-latency flag is asked for; where it is refused (pseudo-terminals, some
//   drivers) that is noted in lowLatencyNote(), not fatal.
// - After the device goes away it is looked for again, by the serial number it had (a USB
//   adapter may come back under another name), else by its port name or path.
// - Qt 6.4 reports a vanished pseudo-terminal as ReadError in a tight loop instead of
//   ResourceError: ReadError and ResourceError both count as the device lost; the port is closed
//   at once, so the loop stops, and reopening waits for the retry timer.

#include "link/SerialSettings.h"
#include "link/Transport.h"

#include <QSerialPort>

namespace zmp::link {

class SerialTransport : public Transport {
    Q_OBJECT
public:
    explicit SerialTransport(SerialSettings settings, QObject* parent = nullptr);
    ~SerialTransport() override;

    bool write(std::span<const std::uint8_t> bytes) override;
    [[nodiscard]] QString describe() const override;

    [[nodiscard]] const SerialSettings& settings() const { return settings_; }
    /// The serial number of the device last opened (empty for pseudo-terminals).
    [[nodiscard]] QString serialNumber() const { return serialNumber_; }
    /// Why the low-latency flag is not set, or empty when it is.
    [[nodiscard]] QString lowLatencyNote() const { return lowLatencyNote_; }

protected:
    Attempt attemptOpen(QString& error) override;
    void release() override;

private:
    QString resolvePort() const;
    void onReadyRead();
    void onError(QSerialPort::SerialPortError error);

    SerialSettings settings_;
    QSerialPort port_{this}; // a child: moves with the transport to the loop's thread
    QString serialNumber_;
    QString lowLatencyNote_;
};

} // namespace zmp::link
