#include "widgets/ConnectionPanel.h"

#include "link/KeyFile.h"
#include "link/MonotonicClock.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QIntValidator>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace zmp::widgets {

namespace {

constexpr int kMinBaud = 50;
constexpr int kMaxBaud = 4'000'000;

/// "CP2102 USB to UART — Silicon Labs — serial 0001", as much as the system knows.
QString details(const QSerialPortInfo& info) {
    QStringList parts;
    if (!info.description().isEmpty())
        parts << info.description();
    if (!info.manufacturer().isEmpty())
        parts << info.manufacturer();
    if (!info.serialNumber().isEmpty())
        parts << QObject::tr("serial number %1").arg(info.serialNumber());
    return parts.join(QStringLiteral(" — "));
}

} // namespace

ConnectionPanel::ConnectionPanel(QWidget* parent, PortLister ports, int refreshMs)
    : QWidget(parent)
    , ports_(ports ? std::move(ports) : PortLister(&QSerialPortInfo::availablePorts)) {
    qRegisterMetaType<zmp::widgets::ConnectionChoice>();
    setObjectName("connectionPanel");
    form_ = new QFormLayout(this);

    kind_ = new QComboBox(this);
    kind_->setObjectName("targetKind");
    kind_->addItem(tr("Serial port"), int(ConnectionChoice::Kind::Serial));
    kind_->addItem(tr("TCP (Wi-Fi serial bridge)"), int(ConnectionChoice::Kind::Tcp));
    kind_->addItem(tr("Simulated robot (built-in)"), int(ConnectionChoice::Kind::Simulator));
    form_->addRow(tr("Robot"), kind_);

    port_ = new QComboBox(this);
    port_->setObjectName("serialPort");
    port_->setEditable(true); // any path: a pseudo-terminal, a udev symlink
    port_->lineEdit()->setPlaceholderText(tr("/dev/ttyUSB0 or a path"));
    port_->setToolTip(tr("The ports found are listed (refreshed as devices come and go); any "
                         "device path can be typed."));
    form_->addRow(tr("Port"), port_);
    portDetails_ = new QLabel(this);
    portDetails_->setObjectName("portDetails");
    portDetails_->setWordWrap(true);
    form_->addRow(QString(), portDetails_);

    baud_ = new QComboBox(this);
    baud_->setObjectName("baudRate");
    baud_->setEditable(true);
    for (int rate : {9600, 57600, 115200, 230400, 460800, 921600, 1000000}) {
        baud_->addItem(QString::number(rate));
    }
    baud_->setValidator(new QIntValidator(1, kMaxBaud, baud_));
    baud_->setToolTip(
        tr("Bits per second, %1 to %2: pick one or type it.").arg(kMinBaud).arg(kMaxBaud));
    form_->addRow(tr("Baud rate"), baud_);

    host_ = new QLineEdit(this);
    host_->setObjectName("tcpHost");
    host_->setPlaceholderText(tr("host name or address"));
    tcpPort_ = new QSpinBox(this);
    tcpPort_->setObjectName("tcpPort");
    tcpPort_->setRange(1, 65535);
    tcpPort_->setValue(5555);
    auto* tcpRow = new QHBoxLayout;
    tcpRow->addWidget(host_, 1);
    tcpRow->addWidget(new QLabel(QStringLiteral(":"), this));
    tcpRow->addWidget(tcpPort_);
    form_->addRow(tr("TCP"), tcpRow);

    keyFile_ = new QLineEdit(this);
    keyFile_->setObjectName("keyFile");
    keyFile_->setPlaceholderText(tr("none: not authenticated"));
    keyFile_->setToolTip(tr("The link's key file (zmpctl key new NAME writes one, readable by "
                            "you only); the robot must have the same. Empty: the link is not "
                            "authenticated, and a keyed robot refuses it."));
    auto* browse = new QPushButton(tr("Choose…"), this);
    browse->setObjectName("chooseKeyFile");
    // Not modal: the emergency stop's keys and the rest of the window stay live while it is up.
    keyDialog_ = new QFileDialog(this, tr("The link's key file"), link::keyFolder(),
                                 tr("Key files (*.key);;All files (*)"));
    keyDialog_->setObjectName("keyFileDialog");
    keyDialog_->setFileMode(QFileDialog::ExistingFile);
    connect(browse, &QPushButton::clicked, keyDialog_, [this] {
        keyDialog_->show();
        keyDialog_->raise();
    });
    connect(keyDialog_, &QFileDialog::fileSelected, keyFile_, [this](const QString& path) {
        keyFile_->setText(path);
        choiceError_->hide();
    });
    auto* keyRow = new QHBoxLayout;
    keyRow->addWidget(keyFile_, 1);
    keyRow->addWidget(browse);
    form_->addRow(tr("Key file"), keyRow);

    choiceError_ = new QLabel(this);
    choiceError_->setObjectName("choiceError");
    choiceError_->setWordWrap(true);
    choiceError_->setStyleSheet(QStringLiteral("color: #c62828"));
    choiceError_->hide();
    form_->addRow(choiceError_);

    connect_ = new QPushButton(tr("Connect"), this);
    connect_->setObjectName("connectTargetButton");
    disconnect_ = new QPushButton(tr("Disconnect"), this);
    disconnect_->setObjectName("disconnectTargetButton");
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(connect_);
    buttons->addWidget(disconnect_);
    form_->addRow(buttons);

    stateLabel_ = new QLabel(this);
    stateLabel_->setObjectName("connectionState");
    stateLabel_->setStyleSheet(QStringLiteral("font-weight: bold"));
    reasonLabel_ = new QLabel(this);
    reasonLabel_->setObjectName("connectionReason");
    reasonLabel_->setWordWrap(true);
    reasonLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form_->addRow(stateLabel_);
    form_->addRow(reasonLabel_);

    connect(kind_, &QComboBox::currentIndexChanged, this, &ConnectionPanel::updateFields);
    connect(port_, &QComboBox::currentTextChanged, this, &ConnectionPanel::showPortDetails);
    connect(connect_, &QPushButton::clicked, this, &ConnectionPanel::requestConnect);
    connect(disconnect_, &QPushButton::clicked, this, &ConnectionPanel::disconnectRequested);
    for (QLineEdit* edit : {port_->lineEdit(), baud_->lineEdit(), host_, keyFile_}) {
        connect(edit, &QLineEdit::textEdited, choiceError_, &QLabel::hide);
    }
    connect(&refresh_, &QTimer::timeout, this, &ConnectionPanel::refreshPorts);
    connect(&countdown_, &QTimer::timeout, this, &ConnectionPanel::updateStateText);
    countdown_.setInterval(200);
    refreshPorts();
    if (refreshMs > 0) {
        refresh_.start(refreshMs);
    }
    baud_->setCurrentText(QStringLiteral("115200"));
    kind_->setCurrentIndex(2);
    updateFields();
    showState(state_);
}

void ConnectionPanel::setChoice(const ConnectionChoice& c) {
    kind_->setCurrentIndex(kind_->findData(int(c.kind)));
    if (c.kind == ConnectionChoice::Kind::Serial) {
        port_->setCurrentText(c.port);
        baud_->setCurrentText(QString::number(c.baud));
    } else if (c.kind == ConnectionChoice::Kind::Tcp) {
        host_->setText(c.host);
        tcpPort_->setValue(c.tcpPort);
    }
    keyFile_->setText(c.keyFile);
    updateFields();
}

ConnectionChoice ConnectionPanel::choice() const {
    ConnectionChoice c;
    c.kind = static_cast<ConnectionChoice::Kind>(kind_->currentData().toInt());
    c.port = port_->currentText().trimmed();
    c.baud = baud_->currentText().trimmed().toInt();
    c.host = host_->text().trimmed();
    c.tcpPort = static_cast<quint16>(tcpPort_->value());
    c.keyFile = keyFile_->text().trimmed();
    return c;
}

QString ConnectionPanel::problem() const {
    const ConnectionChoice c = choice();
    switch (c.kind) {
    case ConnectionChoice::Kind::Serial: {
        if (c.port.isEmpty()) {
            return tr("Port: pick a serial port or type its path");
        }
        bool ok = false;
        const int baud = baud_->currentText().trimmed().toInt(&ok);
        if (!ok || baud < kMinBaud || baud > kMaxBaud) {
            return tr("Baud rate: '%1' is not a whole number from %2 to %3")
                .arg(baud_->currentText())
                .arg(kMinBaud)
                .arg(kMaxBaud);
        }
        return {};
    }
    case ConnectionChoice::Kind::Tcp:
        return c.host.isEmpty() ? tr("TCP: type the bridge's host name or address") : QString();
    case ConnectionChoice::Kind::Simulator:
        return {};
    }
    return {};
}

void ConnectionPanel::addOptionRow(const QString& label, QWidget* field) {
    int row = 0;
    QFormLayout::ItemRole role{};
    form_->getWidgetPosition(choiceError_, &row, &role);
    form_->insertRow(row, label, field); // above the choice's error and the buttons
}

std::optional<link::LinkKey> ConnectionPanel::readKey() const {
    const QString path = keyFile_->text().trimmed();
    if (path.isEmpty())
        return std::nullopt;
    return link::readKeyFile(path);
}

void ConnectionPanel::refuse(const QString& why) {
    choiceError_->setText(why); // where it was typed; nothing is asked of the link
    choiceError_->show();
}

bool ConnectionPanel::explainKeyFile() {
    try {
        readKey();
        return true;
    } catch (const link::KeyFileError& e) {
        refuse(tr("Key file: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
}

QString ConnectionPanel::choiceErrorText() const {
    return choiceError_->isHidden() ? QString() : choiceError_->text();
}

void ConnectionPanel::requestConnect() {
    if (const QString why = problem(); !why.isEmpty()) {
        refuse(why);
        return;
    }
    ConnectionChoice c = choice();
    try {
        c.key = readKey(); // read now, as --key reads it: a changed file is read again
    } catch (const link::KeyFileError& e) {
        refuse(tr("Key file: %1").arg(QString::fromStdString(e.what())));
        return;
    }
    choiceError_->hide();
    emit connectRequested(c);
}

void ConnectionPanel::updateFields() {
    const auto kind = static_cast<ConnectionChoice::Kind>(kind_->currentData().toInt());
    const bool serial = kind == ConnectionChoice::Kind::Serial;
    const bool tcp = kind == ConnectionChoice::Kind::Tcp;
    port_->setEnabled(serial);
    portDetails_->setEnabled(serial);
    baud_->setEnabled(serial);
    host_->setEnabled(tcp);
    tcpPort_->setEnabled(tcp);
    choiceError_->hide();
}

void ConnectionPanel::refreshPorts() {
    const QList<QSerialPortInfo> found = ports_();
    QStringList locations;
    for (const QSerialPortInfo& info : found) {
        locations << info.systemLocation();
    }
    QStringList listed;
    for (int i = 0; i < port_->count(); ++i) {
        listed << port_->itemText(i);
    }
    if (locations == listed) {
        return; // nothing came or went: the list and the typed text stay as they are
    }
    const QString typed = port_->currentText(); // a typed path is never replaced
    port_->blockSignals(true);
    port_->clear();
    for (const QSerialPortInfo& info : found) {
        port_->addItem(info.systemLocation());
        port_->setItemData(port_->count() - 1, details(info), Qt::ToolTipRole);
    }
    port_->setCurrentText(typed);
    port_->blockSignals(false);
    showPortDetails();
}

void ConnectionPanel::showPortDetails() {
    const int index = port_->findText(port_->currentText());
    const QString text =
        index >= 0 ? port_->itemData(index, Qt::ToolTipRole).toString() : QString();
    portDetails_->setText(
        index >= 0 ? (text.isEmpty() ? tr("(the system names no details)") : text)
                   : (port_->currentText().isEmpty()
                          ? (port_->count() == 1 ? tr("1 port found")
                                                 : tr("%1 ports found").arg(port_->count()))
                          : tr("not among the ports found: a typed path")));
}

void ConnectionPanel::showState(const link::ConnectionState& state) {
    state_ = state;
    using Phase = link::ConnectionState::Phase;
    disconnect_->setEnabled(state.phase != Phase::Disconnected);
    const char* colour = "";
    switch (state.phase) {
    case Phase::Connected:
        colour = "color: #2e7d32";
        break;
    case Phase::Lost:
    case Phase::Refused:
        colour = "color: #c62828";
        break;
    case Phase::Connecting:
    case Phase::Reconnecting:
        colour = "color: #b06000";
        break;
    case Phase::Disconnected:
        break;
    }
    stateLabel_->setStyleSheet(QStringLiteral("font-weight: bold; ") + QLatin1String(colour));
    reasonLabel_->setText(state.reason);
    if (state.nextAttemptNs) {
        countdown_.start();
    } else {
        countdown_.stop();
    }
    updateStateText();
}

void ConnectionPanel::updateStateText() {
    QString text = QString::fromLatin1(link::toString(state_.phase));
    text[0] = text[0].toUpper();
    if (state_.failedAttempts > 0) {
        text += state_.failedAttempts == 1 ? tr(" — 1 attempt failed")
                                           : tr(" — %1 attempts failed").arg(state_.failedAttempts);
    }
    if (state_.nextAttemptNs) {
        const double inS = std::max<double>(
            0.0, static_cast<double>(*state_.nextAttemptNs - link::monotonicNs()) * 1e-9);
        text += tr(", next in %1 s").arg(inS, 0, 'f', 1);
    }
    stateLabel_->setText(text);
}

QString ConnectionPanel::stateText() const {
    return stateLabel_->text();
}

QString ConnectionPanel::reasonText() const {
    return reasonLabel_->text();
}

} // namespace zmp::widgets
