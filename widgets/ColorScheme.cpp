#include "widgets/ColorScheme.h"

#include <QApplication>
#include <QPalette>
#include <QStyleHints>

#include <optional>

namespace zmp::widgets {

namespace {

/// The platform's palette as it was before the console changed it.
const QPalette& desktopPalette() {
    static const QPalette palette = QApplication::palette();
    return palette;
}

QPalette make(QColor window, QColor base, QColor alternate, QColor text, QColor button,
              QColor highlight, QColor disabledText) {
    QPalette p;
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, alternate);
    p.setColor(QPalette::ToolTipBase, base);
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, disabledText);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, button);
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, Qt::red);
    p.setColor(QPalette::Highlight, highlight);
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::Link, highlight);
    for (auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText}) {
        p.setColor(QPalette::Disabled, role, disabledText);
    }
    return p;
}

} // namespace

QString ColorScheme::name(Choice choice) {
    switch (choice) {
    case Choice::Light:
        return QStringLiteral("light");
    case Choice::Dark:
        return QStringLiteral("dark");
    case Choice::FollowDesktop:
        break;
    }
    return QStringLiteral("desktop");
}

ColorScheme::Choice ColorScheme::fromName(const QString& name) {
    if (name == QLatin1String("light")) {
        return Choice::Light;
    }
    if (name == QLatin1String("dark")) {
        return Choice::Dark;
    }
    return Choice::FollowDesktop;
}

bool ColorScheme::desktopIsDark() {
#if QT_VERSION >= QT_VERSION_CHECK(6, 5, 0)
    const auto scheme = QGuiApplication::styleHints()->colorScheme();
    if (scheme != Qt::ColorScheme::Unknown) {
        return scheme == Qt::ColorScheme::Dark;
    }
#endif
    return desktopPalette().color(QPalette::Window).lightness() < 128;
}

QPalette ColorScheme::light() {
    return make(QColor(0xef, 0xef, 0xef), Qt::white, QColor(0xf5, 0xf5, 0xf5), Qt::black,
                QColor(0xe6, 0xe6, 0xe6), QColor(0x30, 0x8c, 0xc6), QColor(0x90, 0x90, 0x90));
}

QPalette ColorScheme::dark() {
    return make(QColor(0x2b, 0x2b, 0x2b), QColor(0x1e, 0x1e, 0x1e), QColor(0x32, 0x32, 0x32),
                QColor(0xe8, 0xe8, 0xe8), QColor(0x3a, 0x3a, 0x3a), QColor(0x3d, 0x8e, 0xd8),
                QColor(0x80, 0x80, 0x80));
}

bool ColorScheme::isDark(const QPalette& palette) {
    return palette.color(QPalette::Base).lightness() < 128;
}

PlotColours ColorScheme::plotColours(const QPalette& palette) {
    PlotColours c;
    if (!isDark(palette)) {
        // On white: the measured signals in full colour, references and designs darker.
        c.canvas = Qt::white;
        c.grid = QColor(200, 200, 200);
        c.curves = {{QColor(0, 90, 200), QColor(215, 50, 30), QColor(110, 110, 110)},
                    {QColor(140, 60, 170)},
                    {QColor(40, 145, 60), QColor(20, 70, 30)},
                    {QColor(200, 105, 0), QColor(110, 60, 0)}};
        c.footEdge = QColor(90, 90, 90);
        c.footLabel = QColor(70, 70, 70);
        c.stepNumber = QColor(60, 60, 60);
        c.runBreak = QColor(120, 120, 120);
        c.legendText = Qt::black;
        c.legendBackground = QColor(255, 255, 255, 210);
        c.legendBorder = QColor(180, 180, 180);
        c.cursorText = QColor(20, 20, 20);
        c.cursorBackground = QColor(255, 255, 255, 220);
        return c;
    }
    // On near-black: the measured signals bright, references and designs paler (the line
    // style tells them apart, as in the light set); the grid dim, under every curve.
    c.canvas = QColor(0x1e, 0x1e, 0x1e);
    c.grid = QColor(75, 75, 75);
    c.curves = {{QColor(90, 160, 255), QColor(255, 110, 90), QColor(170, 170, 170)},
                {QColor(200, 140, 255)},
                {QColor(60, 190, 80), QColor(170, 235, 170)},
                {QColor(255, 160, 40), QColor(255, 215, 150)}};
    c.footEdge = QColor(190, 190, 190);
    c.footLabel = QColor(215, 215, 215);
    c.stepNumber = QColor(225, 225, 225);
    c.runBreak = QColor(160, 160, 160);
    c.legendText = QColor(0xe8, 0xe8, 0xe8);
    c.legendBackground = QColor(0x1e, 0x1e, 0x1e, 210);
    c.legendBorder = QColor(100, 100, 100);
    c.cursorText = QColor(0xe8, 0xe8, 0xe8);
    c.cursorBackground = QColor(0x1e, 0x1e, 0x1e, 220);
    return c;
}

void ColorScheme::apply(Choice choice) {
    (void)desktopPalette(); // kept before the first change
    switch (choice) {
    case Choice::Light:
        QApplication::setPalette(light());
        break;
    case Choice::Dark:
        QApplication::setPalette(dark());
        break;
    case Choice::FollowDesktop:
        QApplication::setPalette(desktopPalette());
        break;
    }
}

} // namespace zmp::widgets
