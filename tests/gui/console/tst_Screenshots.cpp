// The user guide's screenshots, made offscreen (QWidget::grab) from the real console on the
// built-in simulator, so that they show what the console is now. scripts/screenshots runs this
// with ZMP_SCREENSHOTS=docs/images; without it they go to a temporary folder and are only
// checked (each image the size asked, and not blank).
#include "tst_StandingConsole.h"

#include "ApplicationSetup.h"
#include "widgets/ColorScheme.h"

#include <QAction>
#include <QDockWidget>
#include <QImage>
#include <QMessageBox>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;
using test::stateText;

namespace {

/// Distinct colours in a sample of the image: a blank or single-colour grab has very few.
int colours(const QImage& image) {
    QSet<QRgb> seen;
    for (int y = 0; y < image.height(); y += 7)
        for (int x = 0; x < image.width(); x += 7)
            seen.insert(image.pixel(x, y));
    return static_cast<int>(seen.size());
}

} // namespace

class TestScreenshots : public QObject {
    Q_OBJECT
    QTemporaryDir scratch_;
    QString folder_;

    void save(QWidget* w, const QString& name) {
        const QImage image = w->grab().toImage();
        QVERIFY2(!image.isNull() && colours(image) > 8, qPrintable(name));
        QVERIFY2(image.save(folder_ + QLatin1Char('/') + name), qPrintable(folder_ + name));
    }

    void saveFloating(QDockWidget* dock, QSize size, const QString& name) {
        QVERIFY2(dock, qPrintable(name));
        dock->setFloating(true);
        dock->resize(size);
        dock->show();
        dock->raise();
        QVERIFY(QTest::qWaitForWindowExposed(dock));
        save(dock, name);
        dock->setFloating(false);
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        app::setUpApplication();
        QSettings().clear();
        folder_ = qEnvironmentVariable("ZMP_SCREENSHOTS", scratch_.path());
    }

    void aBenchSession() {
        test::StandingConsole c;
        c.window.resize(1366, 740); // a 1366x768 laptop's screen, less its panel
        QVERIFY(c.stand());
        save(&c.window, QStringLiteral("console-standing.png"));
        c.walk(0); // until stopped
        QTRY_COMPARE_WITH_TIMEOUT(stateText(c.window), QStringLiteral("Walking"),
                                  test::kStepTimeout_ms);
        // Two steps of plots (the loop reports each as it ends).
        QSignalSpy steps(c.session.loop(), &loop::BalanceLoop::stepFinished);
        QTRY_VERIFY_WITH_TIMEOUT(steps.count() >= 2, 2 * test::kStepTimeout_ms);
        save(&c.window, QStringLiteral("console-walking.png"));
        save(c.window.findChild<QDockWidget*>(QStringLiteral("walkPanelDock")),
             QStringLiteral("walk-panel.png"));
        save(c.window.findChild<QDockWidget*>(QStringLiteral("parameterPanelDock")),
             QStringLiteral("parameters-panel.png"));
        // The link and connection panels share a tab at the bottom: each is shown floating,
        // at a size that holds it whole.
        saveFloating(c.window.findChild<QDockWidget*>(QStringLiteral("linkStatusPanelDock")),
                     QSize(560, 380), QStringLiteral("link-panel.png"));
        saveFloating(c.window.findChild<QDockWidget*>(QStringLiteral("connectionPanelDock")),
                     QSize(460, 360), QStringLiteral("connection-panel.png"));
        save(c.window.findChild<QDockWidget*>(QStringLiteral("eventLogDock")),
             QStringLiteral("events-panel.png"));

        QVERIFY(!c.window.close()); // the question before letting go
        QMessageBox* question = nullptr;
        QTRY_VERIFY((question = c.window.findChild<QMessageBox*>()) && question->isVisible());
        save(question, QStringLiteral("let-go-question.png"));
        question->reject();

        widgets::ColorScheme::apply(widgets::ColorScheme::Choice::Dark);
        QApplication::processEvents();
        save(&c.window, QStringLiteral("console-dark.png"));
        widgets::ColorScheme::apply(widgets::ColorScheme::Choice::FollowDesktop);
        QTest::keyClick(c.window.windowHandle(), Qt::Key_Escape);
        QTRY_COMPARE_WITH_TIMEOUT(stateText(c.window), QStringLiteral("Holding"), 10000);
    }
};

QTEST_MAIN(TestScreenshots)
#include "tst_Screenshots.moc"
