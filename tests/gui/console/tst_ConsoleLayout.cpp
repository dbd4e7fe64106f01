// The console's window on the screens operators have, offscreen, with fresh settings: a
// 1366x768 laptop (the first screen: the window fits itself to it as at every start), 1280x720
// and 1920x1080 (the window fitted to them as to the screen it starts on). On each: every dock's
// content is at least as wide as it needs (no horizontal scroll bar, no text cut at the right),
// the Sessions table shows five rows at least, the robot's commands and the Sessions dock's
// buttons are in view and every button is within its dock's width and the window, and the
// separator between the plots and the bottom docks moves (the plots yield height).
#include "ApplicationSetup.h"
#include "ConsoleSession.h"
#include "MainWindow.h"

#include "robot/DescriptionLoader.h"
#include "tst_ConsoleWindow.h"
#include "widgets/LivePlots.h"
#include "widgets/WindowFit.h"

#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;

namespace {

/// The offscreen platform's screens (its configfile): the sizes under test, side by side. The
/// platform adds them in the order of their names: the first is the primary screen.
constexpr struct {
    const char* name;
    int width;
    int height;
} kScreens[] = {{"1-laptop", 1366, 768}, {"2-small", 1280, 720}, {"3-hd", 1920, 1080}};

QScreen* screenNamed(const QString& name) {
    for (QScreen* s : QGuiApplication::screens())
        if (s->name() == name)
            return s;
    return nullptr;
}

/// `w`'s rectangle in `ancestor`'s coordinates.
QRect rectIn(const QWidget* w, const QWidget* ancestor) {
    return QRect(w->mapTo(ancestor, QPoint(0, 0)), w->size());
}

QString describe(const QWidget* w) {
    return QStringLiteral("%1 %2x%3+%4+%5")
        .arg(w->objectName())
        .arg(w->width())
        .arg(w->height())
        .arg(w->x())
        .arg(w->y());
}

} // namespace

class TestConsoleLayout : public QObject {
    Q_OBJECT

    /// Shows `window` fitted to the screen named `name`, as with fresh settings.
    static bool showOn(app::MainWindow& window, const QString& name) {
        QScreen* screen = screenNamed(name);
        if (!screen)
            return false;
        if (screen != QGuiApplication::primaryScreen()) // the first is fitted at construction
            widgets::WindowFit::fitTo(window, *screen);
        window.show();
        return QTest::qWaitForWindowExposed(&window);
    }

    /// Brings every dock of `window` to the front of its tabs, in turn, and runs `check` on it.
    template <typename Check> static void eachDock(app::MainWindow& window, Check check) {
        for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
            dock->raise();
            QApplication::sendPostedEvents();
            QVERIFY2(QTest::qWaitFor([dock] { return dock->widget()->isVisible(); }, 5000),
                     qPrintable(dock->objectName()));
            check(dock, qobject_cast<QScrollArea*>(dock->widget()));
        }
    }

    static void addScreens() {
        QTest::addColumn<QString>("screen");
        for (const auto& s : kScreens)
            QTest::newRow(qPrintable(QStringLiteral("%1x%2").arg(s.width).arg(s.height)))
                << QString::fromLatin1(s.name);
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        app::setUpApplication();
        QSettings().clear(); // fresh settings: no layout of another day
        QCOMPARE(QGuiApplication::primaryScreen()->name(), QString::fromLatin1(kScreens[0].name));
    }
    void cleanup() { QSettings().clear(); }

    // Nothing is cut at the right: every dock at least as wide as its content needs.
    void everyDockIsAsWideAsItsContent_data() { addScreens(); }
    void everyDockIsAsWideAsItsContent() {
        QFETCH(QString, screen);
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        QVERIFY(showOn(window, screen));
        QVERIFY2(screenNamed(screen)->availableGeometry().contains(window.frameGeometry()),
                 qPrintable(describe(&window)));
        eachDock(window, [](QDockWidget* dock, QScrollArea* scroll) {
            QVERIFY2(scroll, qPrintable(dock->objectName()));
            const int needs = scroll->widget()->minimumSizeHint().width();
            QVERIFY2(scroll->viewport()->width() >= needs,
                     qPrintable(QStringLiteral("%1: %2 px shown, %3 needed")
                                    .arg(dock->objectName())
                                    .arg(scroll->viewport()->width())
                                    .arg(needs)));
            QVERIFY2(!scroll->horizontalScrollBar()->isVisible(), qPrintable(dock->objectName()));
        });
    }

    // Every button within its dock's width and the window; the Walk dock's and the Sessions
    // dock's in view without scrolling.
    void everyButtonIsWithinTheWindow_data() { addScreens(); }
    void everyButtonIsWithinTheWindow() {
        QFETCH(QString, screen);
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        QVERIFY(showOn(window, screen));
        // In view without scrolling: the robot's commands with the emergency stop, and the
        // Sessions dock's buttons (the gait's, below the walk's result, may scroll at 1280x720).
        const auto inView = [](QDockWidget* dock, QPushButton* b) {
            return dock->objectName() == QLatin1String("sessionBrowserDock") ||
                   b->parentWidget()->objectName() == QLatin1String("walkControls");
        };
        eachDock(window, [&](QDockWidget* dock, QScrollArea* scroll) {
            QVERIFY(scroll);
            const QRect viewport = rectIn(scroll->viewport(), &window);
            for (QPushButton* b : dock->findChildren<QPushButton*>()) {
                if (!b->isVisibleTo(dock))
                    continue;
                const QRect r = rectIn(b, &window);
                const QString what = describe(dock) + QLatin1Char(' ') + describe(b) +
                                     QStringLiteral(" in ") + describe(scroll->viewport()) +
                                     QStringLiteral(" wanting %1").arg(dock->sizeHint().height());
                QVERIFY2(r.left() >= std::max(0, viewport.left()) &&
                             r.right() <= std::min(window.width() - 1, viewport.right()),
                         qPrintable(what));
                if (inView(dock, b))
                    QVERIFY2(viewport.contains(r), qPrintable(what));
            }
        });
    }

    // The Sessions table shows five rows at least, in the height it is given.
    void theSessionsTableShowsFiveRows_data() { addScreens(); }
    void theSessionsTableShowsFiveRows() {
        QFETCH(QString, screen);
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        QVERIFY(showOn(window, screen));
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("sessionBrowserDock"));
        QVERIFY(dock);
        dock->raise();
        auto* table = window.findChild<QTableView*>(QStringLiteral("sessionTable"));
        QVERIFY(table);
        QTRY_VERIFY(table->isVisible());
        const int row = table->verticalHeader()->defaultSectionSize();
        QVERIFY2(table->viewport()->height() >= 5 * row,
                 qPrintable(QStringLiteral("%1 px for rows of %2 px; the dock %3")
                                .arg(table->viewport()->height())
                                .arg(row)
                                .arg(describe(dock))));
    }

    // The separator between the plots and the bottom docks moves: dragged down, the bottom
    // docks give height back to the plots; dragged up again, they take it. The plots keep their
    // minimum, and the bottom docks have more than a few lines (the plots yield to them).
    void theSeparatorAboveTheBottomDocksMoves_data() { addScreens(); }
    void theSeparatorAboveTheBottomDocksMoves() {
        QFETCH(QString, screen);
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        QVERIFY(showOn(window, screen));
        auto* events = window.findChild<QDockWidget*>(QStringLiteral("eventLogDock"));
        QWidget* plots = window.centralWidget();
        QVERIFY(events && plots);
        QVERIFY2(plots->height() >= plots->minimumSizeHint().height(), qPrintable(describe(plots)));
        QVERIFY2(events->height() >= 12 * window.fontMetrics().lineSpacing(),
                 qPrintable(describe(events)));
        const int before = events->height();
        // The separator: the gap between the plots' bottom and the dock's top.
        const int gapTop = rectIn(plots, &window).bottom() + 1;
        const int gapBottom = rectIn(events, &window).top();
        QVERIFY2(gapBottom > gapTop,
                 qPrintable(describe(plots) + QLatin1Char(' ') + describe(events)));
        const QPoint grip(rectIn(events, &window).center().x(), (gapTop + gapBottom) / 2);
        // The main window moves its separator on a timer after each mouse move: the test waits
        // for it, as the event loop does between an operator's moves.
        QTest::mousePress(&window, Qt::LeftButton, {}, grip);
        QTest::mouseMove(&window, grip + QPoint(0, 60));
        QTRY_VERIFY2(
            events->height() <= before - 40,
            qPrintable(QStringLiteral("%1 px, %2 before").arg(events->height()).arg(before)));
        QTest::mouseMove(&window, grip - QPoint(0, 10));
        QTRY_VERIFY2(
            events->height() >= before - 5,
            qPrintable(QStringLiteral("%1 px, %2 before").arg(events->height()).arg(before)));
        QTest::mouseRelease(&window, Qt::LeftButton, {}, grip - QPoint(0, 10));
        QVERIFY(plots->height() >= plots->minimumSizeHint().height());
    }
};

int main(int argc, char** argv) {
    // The offscreen platform with the screens under test, side by side (its configfile).
    QTemporaryDir dir;
    if (!dir.isValid())
        qFatal("no temporary folder");
    QString screens;
    int x = 0;
    for (const auto& s : kScreens) {
        screens += QStringLiteral(R"(%1{"name": "%2", "x": %3, "y": 0, "width": %4, "height": %5,
                                     "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1})")
                       .arg(screens.isEmpty() ? QString() : QStringLiteral(","))
                       .arg(QString::fromLatin1(s.name))
                       .arg(x)
                       .arg(s.width)
                       .arg(s.height);
        x += s.width;
    }
    QFile config(dir.filePath(QStringLiteral("screens.json")));
    if (!config.open(QIODevice::WriteOnly) ||
        config.write(QStringLiteral(R"({"screens": [%1]})").arg(screens).toUtf8()) < 0)
        qFatal("cannot write the screens' configuration");
    config.close();
    qputenv("QT_QPA_PLATFORM",
            QByteArray("offscreen:configfile=") + QFile::encodeName(config.fileName()));
    QApplication app(argc, argv);
    TestConsoleLayout test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "tst_ConsoleLayout.moc"
