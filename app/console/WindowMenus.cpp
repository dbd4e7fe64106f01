#include "WindowMenus.h"

#include "widgets/ColorScheme.h"
#include "widgets/SettingsStore.h"

#include <QAction>
#include <QActionGroup>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>

namespace zmp::app {

WindowMenus::WindowMenus(QMainWindow& window)
    : QObject(&window) {
    QMenuBar* bar = window.menuBar();
    file_ = bar->addMenu(tr("&File"));
    robot_ = bar->addMenu(tr("&Robot"));
    robot_->setObjectName("robotMenu");
    sessions_ = bar->addMenu(tr("&Sessions"));
    sessions_->setObjectName("sessionsMenu");
    experiments_ = bar->addMenu(tr("E&xperiments"));
    experiments_->setObjectName("experimentsMenu");
    view_ = bar->addMenu(tr("&View"));
    view_->setObjectName("viewMenu");
    panels_ = view_->addMenu(tr("&Panels"));
    panels_->setObjectName("panelsMenu");
    addAppearance();
    help_ = bar->addMenu(tr("&Help"));
}

void WindowMenus::addAppearance() {
    using widgets::ColorScheme;
    auto* menu = view_->addMenu(tr("&Colours"));
    menu->setObjectName("colourMenu");
    auto* group = new QActionGroup(menu);
    const auto current = ColorScheme::fromName(
        widgets::SettingsStore::section(QStringLiteral("appearance")).value("scheme").toString());
    const std::pair<ColorScheme::Choice, QString> choices[] = {
        {ColorScheme::Choice::FollowDesktop, tr("Follow the &desktop")},
        {ColorScheme::Choice::Light, tr("&Light")},
        {ColorScheme::Choice::Dark, tr("D&ark")}};
    for (const auto& [choice, text] : choices) {
        auto* action = menu->addAction(text);
        action->setObjectName(QStringLiteral("actionColours_") + ColorScheme::name(choice));
        action->setCheckable(true);
        action->setChecked(choice == current);
        group->addAction(action);
        connect(action, &QAction::triggered, this, [c = choice] {
            ColorScheme::apply(c);
            widgets::SettingsStore::setSection(QStringLiteral("appearance"),
                                               {{QStringLiteral("scheme"), ColorScheme::name(c)}});
        });
    }
}

} // namespace zmp::app
