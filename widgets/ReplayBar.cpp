#include "widgets/ReplayBar.h"

#include "session/ReplayPlayer.h"
#include "widgets/ReplayTimeline.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <array>

namespace zmp::widgets {

namespace {
// The speeds offered, within ReplayPlayer's 0.1x..100x.
constexpr std::array kSpeeds{0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0};
} // namespace

ReplayBar::ReplayBar(session::ReplayPlayer& player, QWidget* parent)
    : QWidget(parent)
    , player_(player) {
    setObjectName("replayBar");
    timeline_ = new ReplayTimeline(this);
    timeline_->setTimeline(player.timeline());
    play_ = new QPushButton(tr("Play"), this);
    play_->setObjectName("replayPlay");
    // P, not Space: Space is the emergency stop everywhere in the console (EmergencyStopKeys),
    // a replay window opened beside a live one included.
    play_->setShortcut(Qt::Key_P);
    play_->setToolTip(tr("Play or pause (P)"));
    back_ = new QPushButton(tr("◀ Period"), this);
    back_->setObjectName("replayStepBack");
    back_->setToolTip(tr("One control period back"));
    forward_ = new QPushButton(tr("Period ▶"), this);
    forward_->setObjectName("replayStepForward");
    forward_->setToolTip(tr("One control period forward"));
    speed_ = new QComboBox(this);
    speed_->setObjectName("replaySpeed");
    for (double s : kSpeeds) {
        speed_->addItem(QStringLiteral("%1×").arg(s), s);
    }
    speed_->setCurrentIndex(speed_->findData(player.speed()));
    position_ = new QLabel(this);
    position_->setObjectName("replayPosition");
    position_->setMinimumWidth(position_->fontMetrics().horizontalAdvance("00000.00 / 00000.00 s"));

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(play_);
    buttons->addWidget(back_);
    buttons->addWidget(forward_);
    buttons->addWidget(new QLabel(tr("Speed"), this));
    buttons->addWidget(speed_);
    buttons->addStretch(1);
    buttons->addWidget(position_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->addWidget(timeline_);
    layout->addLayout(buttons);

    connect(play_, &QPushButton::clicked, &player_, [this] {
        if (player_.playing()) {
            player_.pause();
        } else {
            player_.play();
        }
    });
    connect(back_, &QPushButton::clicked, &player_, &session::ReplayPlayer::stepBack);
    connect(forward_, &QPushButton::clicked, &player_, &session::ReplayPlayer::stepForward);
    connect(speed_, &QComboBox::currentIndexChanged, &player_,
            [this](int i) { player_.setSpeed(speed_->itemData(i).toDouble()); });
    connect(timeline_, &ReplayTimeline::seekRequested, &player_, &session::ReplayPlayer::seek);
    connect(&player_, &session::ReplayPlayer::positionChanged, this, &ReplayBar::showPosition);
    connect(&player_, &session::ReplayPlayer::playingChanged, this, &ReplayBar::showPlaying);
    showPosition(player.position_s());
    showPlaying(player.playing());
}

void ReplayBar::showPosition(double t_s) {
    timeline_->setPosition(t_s);
    position_->setText(
        QStringLiteral("%1 / %2 s").arg(t_s, 0, 'f', 2).arg(player_.timeline().end_s, 0, 'f', 2));
}

void ReplayBar::showPlaying(bool playing) {
    play_->setText(playing ? tr("Pause") : tr("Play"));
}

} // namespace zmp::widgets
