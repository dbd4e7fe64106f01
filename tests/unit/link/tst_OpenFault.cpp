// The classes of a failed open and what the operator reads for each (link/OpenFault.h). The
// permission case is checked here on the error codes: these tests run as root, which opens a
// mode-000 device all the same (tst_connection_state says when it can check it for real).
#include "link/OpenFault.h"

#include <QtTest>

#include <cerrno>

using namespace zmp::link;

class TestOpenFault : public QObject {
    Q_OBJECT
private slots:
    void serialErrorsByClass() {
        QCOMPARE(serialOpenFault(QSerialPort::DeviceNotFoundError, ENOENT), OpenFault::NotFound);
        QCOMPARE(serialOpenFault(QSerialPort::PermissionError, EACCES),
                 OpenFault::PermissionDenied);
        QCOMPARE(serialOpenFault(QSerialPort::PermissionError, EPERM), OpenFault::PermissionDenied);
        // Qt says PermissionError for EBUSY and a held lock too: access(2) allowed it.
        QCOMPARE(serialOpenFault(QSerialPort::PermissionError, 0), OpenFault::Busy);
        QCOMPARE(serialOpenFault(QSerialPort::OpenError, 0), OpenFault::Other);
        QCOMPARE(serialOpenFault(QSerialPort::NoError, 0), OpenFault::None);
    }

    void tcpErrorsByClass() {
        QCOMPARE(tcpOpenFault(QAbstractSocket::ConnectionRefusedError), OpenFault::Refused);
        QCOMPARE(tcpOpenFault(QAbstractSocket::HostNotFoundError), OpenFault::HostNotFound);
        QCOMPARE(tcpOpenFault(QAbstractSocket::SocketTimeoutError), OpenFault::TimedOut);
        QCOMPARE(tcpOpenFault(QAbstractSocket::NetworkError), OpenFault::Other);
    }

    void permissionSaysTheFix() {
        const QString text =
            explainOpenFault(OpenFault::PermissionDenied, QStringLiteral("Permission denied"));
        QVERIFY2(text.contains(QStringLiteral("dialout group: sudo adduser $USER dialout, then "
                                              "log in again")),
                 qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("(Permission denied)"))); // the system's words kept
    }

    void eachClassSaysItself() {
        QVERIFY(explainOpenFault(OpenFault::NotFound, {}).contains(QStringLiteral("no such")));
        QVERIFY(explainOpenFault(OpenFault::Busy, {}).contains(QStringLiteral("in use")));
        QVERIFY(explainOpenFault(OpenFault::Refused, {}).contains(QStringLiteral("refused")));
        QVERIFY(explainOpenFault(OpenFault::HostNotFound, {})
                    .contains(QStringLiteral("does not resolve")));
        QCOMPARE(explainOpenFault(OpenFault::Other, QStringLiteral("odd")), QStringLiteral("odd"));
        QCOMPARE(QString::fromLatin1(machineName(OpenFault::PermissionDenied)),
                 QStringLiteral("permission-denied"));
    }
};

QTEST_GUILESS_MAIN(TestOpenFault)
#include "tst_OpenFault.moc"
