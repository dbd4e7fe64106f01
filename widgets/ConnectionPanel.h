#pragma once

#include "link/Authenticator.h"
#include "link/ConnectionState.h"

#include <QSerialPortInfo>
#include <QTimer>
#include <QWidget>

#include <functional>
#include <optional>

class QComboBox;
class QFormLayout;
class QLabel;
class QFileDialog;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace zmp::widgets {

/// Where the operator asks to connect: as the panel's fields say it.
struct ConnectionChoice {
    enum class Kind { Serial, Tcp, Simulator };
    Kind kind = Kind::Simulator;
    QString port;         ///< Serial: a name ("ttyUSB0") or a path ("/dev/pts/3")
    qint32 baud = 115200; ///< Serial
    QString host;         ///< Tcp
    quint16 tcpPort = 0;  ///< Tcp
    /// The link's key file (any kind of target); empty: the link is not authenticated.
    QString keyFile;
    /// The key read from keyFile when Connect was asked (connectRequested()); none otherwise.
    std::optional<link::LinkKey> key;

    friend bool operator==(const ConnectionChoice&, const ConnectionChoice&) = default;
};

/// The connection panel (issue 13): a serial port (found ports listed and refreshed as devices
/// come and go, with their description, manufacturer and serial number; any path may be
/// typed), its baud rate (picked or typed), a TCP host and port (a Wi-Fi serial bridge), or
/// the built-in simulated robot; Connect and Disconnect; and where the connection stands with
/// its reason, as the link says it (link::ConnectionState: the retries and the next attempt's
/// time while it tries). The link's key file, chosen or typed, is read when Connect is asked
/// (the same reading as --key: link::readKeyFile). A choice that cannot be right (no port, a
/// baud rate that is not a number, a key file that is missing, malformed or readable by
/// others) is refused where it was typed, saying why, and nothing is asked.
class ConnectionPanel : public QWidget {
    Q_OBJECT
public:
    using PortLister = std::function<QList<QSerialPortInfo>()>;

    /// `ports` lists the serial ports (default: QSerialPortInfo::availablePorts), asked again
    /// every `refreshMs`.
    explicit ConnectionPanel(QWidget* parent = nullptr, PortLister ports = {},
                             int refreshMs = 1500);

    /// Preselects the fields (the command line's target).
    void setChoice(const ConnectionChoice& choice);
    /// What the fields say now (whether or not it is valid: see problem()).
    ConnectionChoice choice() const;
    /// Why the fields cannot be connected to as they are, naming the field; empty when they can.
    QString problem() const;
    /// A row for a further option of the connection (e.g. the link's key), above the buttons.
    void addOptionRow(const QString& label, QWidget* field);
    /// Says under the fields why the key file cannot be used (as Connect would), e.g. for a
    /// remembered key file that is gone; false when it can be read.
    bool explainKeyFile();
    /// The refusal shown under the fields (empty when none), for tests.
    QString choiceErrorText() const;
    /// The state as shown ("reconnecting — attempt 3, next in 0.4 s"), for tests.
    QString stateText() const;
    QString reasonText() const;

public slots:
    void showState(const zmp::link::ConnectionState& state);
    /// Lists the serial ports again (also on the timer).
    void refreshPorts();

signals:
    void connectRequested(const zmp::widgets::ConnectionChoice& choice);
    void disconnectRequested();

private:
    void requestConnect();
    void updateFields();
    void updateStateText();
    void showPortDetails();
    /// The key of the key file field (none when it is empty); throws link::KeyFileError.
    std::optional<link::LinkKey> readKey() const;
    void refuse(const QString& why);

    PortLister ports_;
    QTimer refresh_;
    QTimer countdown_; ///< the next attempt's time, counted down while it waits
    link::ConnectionState state_;
    QFormLayout* form_ = nullptr;
    QComboBox* kind_ = nullptr;
    QComboBox* port_ = nullptr;
    QLabel* portDetails_ = nullptr;
    QComboBox* baud_ = nullptr;
    QLineEdit* host_ = nullptr;
    QSpinBox* tcpPort_ = nullptr;
    QLineEdit* keyFile_ = nullptr;
    QFileDialog* keyDialog_ = nullptr;
    QLabel* choiceError_ = nullptr;
    QPushButton* connect_ = nullptr;
    QPushButton* disconnect_ = nullptr;
    QLabel* stateLabel_ = nullptr;
    QLabel* reasonLabel_ = nullptr;
};

} // namespace zmp::widgets

Q_DECLARE_METATYPE(zmp::widgets::ConnectionChoice)
