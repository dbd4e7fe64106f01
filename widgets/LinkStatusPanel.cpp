#include "widgets/LinkStatusPanel.h"

#include "link/Messages.h"

#include <QFormLayout>
#include <QLabel>

#include <cmath>

namespace zmp::widgets {

namespace {

QString milliseconds(const std::optional<double>& s) {
    return s ? QStringLiteral("%1 ms").arg(*s * 1e3, 0, 'f', 1) : QStringLiteral("–");
}

QString microseconds(double s) {
    return std::isfinite(s) ? QString::number(s * 1e6, 'f', 0) : QStringLiteral("–");
}

/// The robot's status bits in words, as it reports them (link::StatusBit).
QString robotState(std::uint16_t status) {
    using link::StatusBit;
    QStringList words;
    if (status & StatusBit::Fallen)
        words << QObject::tr("FALLEN");
    if (status & StatusBit::HoldActive)
        words << ((status & StatusBit::CommandTimeout)
                      ? QObject::tr("holding: command timeout (its watchdog)")
                      : QObject::tr("holding"));
    else if (status & StatusBit::CommandTimeout)
        words << QObject::tr("command timeout");
    if (status & StatusBit::ServoFault)
        words << QObject::tr("servo fault");
    if (status & StatusBit::SensorFault)
        words << QObject::tr("sensor fault");
    return words.isEmpty() ? QObject::tr("taking commands") : words.join(QStringLiteral(", "));
}

} // namespace

LinkStatusPanel::LinkStatusPanel(QWidget* parent)
    : QWidget(parent) {
    setObjectName("linkStatusPanel");
    auto* form = new QFormLayout(this);
    description_ = new QLabel(tr("not connected"), this);
    description_->setObjectName("linkDescription");
    description_->setWordWrap(true);
    form->addRow(description_);
    addRow("auth", tr("Authentication"));
    addRow("unauthentic", tr("Not authentic: tag / replayed / stale / other session"));
    addRow("framesIn", tr("Frames in / bytes"));
    addRow("framesOut", tr("Frames out / bytes"));
    addRow("crc", tr("CRC failures"));
    addRow("resyncs", tr("Resyncs / discarded bytes"));
    addRow("gaps", tr("Sequence gaps"));
    addRow("age", tr("Last frame age"));
    addRow("rtt", tr("Round trip (smoothed)"));
    addRow("jitter", tr("Arrival jitter"));
    addRow("losses", tr("Losses / reconnections"));
    addRow("stalls", tr("Console stalls"));
    addRow("drops", tr("Samples dropped (plots)"));
    addRow("latency", tr("Loop latency p50 / p99 / max (10 s)"));
    values_["latency"]->setToolTip(
        tr("Sensor frame arrival to joint command written, in microseconds, over the commands "
           "of the last 10 s"));
    addRow("robot", tr("Robot reports"));
}

void LinkStatusPanel::addRow(const QString& key, const QString& label) {
    auto* value = new QLabel(QStringLiteral("–"), this);
    value->setObjectName(key);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    values_[key] = value;
    static_cast<QFormLayout*>(layout())->addRow(label, value);
}

QString LinkStatusPanel::value(const QString& key) const {
    const auto it = values_.find(key);
    return it == values_.end() ? QString() : it->second->text();
}

void LinkStatusPanel::setDescription(const QString& text) {
    description_->setText(text);
}

void LinkStatusPanel::setFigures(const loop::LoopFigures& f) {
    if (!connected_) {
        return;
    }
    values_["latency"]->setText(f.latency.samples == 0 ? tr("– (no commands)")
                                                       : QStringLiteral("%1 / %2 / %3 µs (%4)")
                                                             .arg(microseconds(f.latency.p50_s),
                                                                  microseconds(f.latency.p99_s),
                                                                  microseconds(f.latency.max_s))
                                                             .arg(f.latency.samples));
    if (f.robotStatus) {
        const std::uint16_t bad = link::StatusBit::Fallen | link::StatusBit::HoldActive |
                                  link::StatusBit::CommandTimeout | link::StatusBit::ServoFault |
                                  link::StatusBit::SensorFault;
        values_["robot"]->setText(robotState(*f.robotStatus));
        values_["robot"]->setStyleSheet((*f.robotStatus & bad)
                                            ? QStringLiteral("color: #c62828; font-weight: bold")
                                            : QString());
    } else {
        values_["robot"]->setText(QStringLiteral("–"));
        values_["robot"]->setStyleSheet(QString());
    }
}

void LinkStatusPanel::showConnection(const link::ConnectionState& state) {
    connected_ = state.phase == link::ConnectionState::Phase::Connected;
    if (state.phase == link::ConnectionState::Phase::Disconnected) {
        clear();
    } else if (!connected_) {
        clearFigures(); // the loop does not command now: they would be stale
    }
}

void LinkStatusPanel::clearFigures() {
    for (const char* key : {"latency", "robot"}) {
        values_[key]->setText(QStringLiteral("–"));
        values_[key]->setStyleSheet(QString());
    }
}

void LinkStatusPanel::clear() {
    for (auto& [key, label] : values_) {
        label->setText(QStringLiteral("–"));
        label->setStyleSheet(QString());
    }
}

void LinkStatusPanel::setStatistics(const link::LinkStatistics& s, quint64 guiDrops) {
    values_["framesIn"]->setText(
        QStringLiteral("%1 / %2").arg(s.received.frames).arg(s.received.bytes));
    values_["framesOut"]->setText(QStringLiteral("%1 / %2").arg(s.framesSent).arg(s.bytesSent));
    values_["crc"]->setText(QString::number(s.received.crcFailures));
    // The bench's link without a key is said so, in the operator's colour for a warning.
    values_["auth"]->setText(s.authenticated ? tr("authenticated (key)") : tr("not authenticated"));
    values_["auth"]->setStyleSheet(s.authenticated ? QString() : QStringLiteral("color: #b06000"));
    const link::AuthStats& a = s.unauthentic;
    values_["unauthentic"]->setText(QStringLiteral("%1 / %2 / %3 / %4")
                                        .arg(a.badMac + a.untagged + a.noKey)
                                        .arg(a.replayed)
                                        .arg(a.stale)
                                        .arg(a.otherSession));
    values_["resyncs"]->setText(
        QStringLiteral("%1 / %2").arg(s.received.resyncs).arg(s.received.bytesDiscarded));
    values_["gaps"]->setText(QString::number(s.received.seqGaps));
    values_["age"]->setText(milliseconds(s.lastSensorFrameAgeS));
    const bool stale = !s.lastSensorFrameAgeS || *s.lastSensorFrameAgeS > 0.1;
    values_["age"]->setStyleSheet(stale ? QStringLiteral("color: #c62828; font-weight: bold")
                                        : QString());
    values_["rtt"]->setText(milliseconds(s.roundTripS) + QStringLiteral(" (") +
                            milliseconds(s.smoothedRoundTripS) + QStringLiteral(")"));
    values_["jitter"]->setText(milliseconds(s.arrivalJitterS));
    values_["losses"]->setText(QStringLiteral("%1 / %2").arg(s.linkLosses).arg(s.reconnections));
    // The watchdog came due while this program was not running: the machine is overloaded.
    values_["stalls"]->setText(QString::number(s.consoleStalls));
    values_["stalls"]->setStyleSheet(s.consoleStalls ? QStringLiteral("color: #b06000")
                                                     : QString());
    values_["drops"]->setText(QString::number(guiDrops));
    values_["drops"]->setStyleSheet(guiDrops ? QStringLiteral("color: #b06000") : QString());
}

} // namespace zmp::widgets
