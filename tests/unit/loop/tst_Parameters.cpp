#include "loop/ActiveParameters.h"
#include "loop/BalanceParameters.h"
#include "loop/ParameterExchange.h"

#include <QtTest>

#include <cmath>
#include <thread>

using namespace zmp::loop;

class TestParameters : public QObject {
    Q_OBJECT
private slots:
    void defaultsAreThePapersRobot() {
        const auto set = ParameterSet::defaults(makeBalanceParameterModel());
        QCOMPARE(set.version(), 1u);
        QCOMPARE(set.choice(param::kReference), std::string("proposed"));
        QCOMPARE(set.value(param::kAlpha), 0.125);  // Table 1's design value
        QCOMPARE(set.value(param::kHSlope), -0.13); // eq. 11
        QCOMPARE(set.value(param::kHIntercept), 0.71);
        QCOMPARE(set.value(param::kStepLength), 0.07);
    }

    void outOfRangeAndUnknownAreRefusedByName() {
        const auto set = ParameterSet::defaults(makeBalanceParameterModel());
        try {
            (void)set.with(param::kStepLength, 0.5);
            QFAIL("accepted 0.5 m");
        } catch (const ParameterError& e) {
            QVERIFY2(std::string(e.what()).find("step-length") != std::string::npos, e.what());
            QVERIFY2(std::string(e.what()).find("0.15") != std::string::npos, e.what());
        }
        QVERIFY_THROWS_EXCEPTION(ParameterError, set.with("no-such", 1));
        QVERIFY_THROWS_EXCEPTION(ParameterError, set.with(param::kAlpha, std::nan("")));
        QVERIFY_THROWS_EXCEPTION(ParameterError, set.withChoice(param::kReference, "best"));
        QVERIFY_THROWS_EXCEPTION(ParameterError, set.with(param::kReference, 1.5));
    }

    // The CoM-state PD is a choice of the controller parameter, its gains within their ranges.
    void theCoMStateControllerAndItsGains() {
        const auto set = ParameterSet::defaults(makeBalanceParameterModel());
        QCOMPARE(set.withChoice(param::kController, "com").choice(param::kController),
                 std::string("com"));
        QCOMPARE(set.value(param::kKc), 3.0); // K's tuning on the twin (docs/controller.md)
        QCOMPARE(set.value(param::kKv), 1.0);
        QCOMPARE(set.with(param::kKc, 15.0).value(param::kKc), 15.0);
        for (const auto& [name, value] :
             {std::pair{param::kKc, 15.5}, std::pair{param::kKc, -1.0}, std::pair{param::kKv, 5.5},
              std::pair{param::kKv, -0.1}}) {
            try {
                (void)set.with(name, value);
                QFAIL(qPrintable(QStringLiteral("accepted %1 = %2").arg(name).arg(value)));
            } catch (const ParameterError& e) {
                QVERIFY2(std::string(e.what()).find(name) != std::string::npos, e.what());
            }
        }
        QVERIFY(isControllerParameter(param::kKc) && isControllerParameter(param::kKv));
        QVERIFY(!isControllerParameter(param::kStepLength));
    }

    void editsMakeNewVersionsAndLeaveTheOldIntact() {
        const auto a = ParameterSet::defaults(makeBalanceParameterModel());
        const auto b = a.with(param::kAlpha, 0.2);
        QCOMPARE(b.version(), 2u);
        QCOMPARE(a.value(param::kAlpha), 0.125);
        QCOMPARE(b.value(param::kAlpha), 0.2);
        const auto diff = b.differences(a);
        QCOMPARE(diff.size(), std::size_t{1});
        QCOMPARE(a.model().specs()[diff[0]].name, std::string(param::kAlpha));
        QVERIFY(b.toJson().find("\"alpha\":0.2") != std::string::npos);
        QVERIFY(b.toJson().find("\"reference\":\"proposed\"") != std::string::npos);
    }

    void immediateChangesApplyAtOnceStepChangesAtTheBoundary() {
        auto v1 = std::make_shared<const ParameterSet>(
            ParameterSet::defaults(makeBalanceParameterModel()));
        ActiveParameters active(v1);
        auto v2 = std::make_shared<const ParameterSet>(
            v1->with(param::kKp, 3.0).with(param::kAlpha, 0.3));
        const auto change = active.offer(v2, false);
        QCOMPARE(change.applied.size(), std::size_t{1});
        QCOMPARE(change.deferred.size(), std::size_t{1});
        QCOMPARE(active.value(param::kKp), 3.0);      // Immediate
        QCOMPARE(active.value(param::kAlpha), 0.125); // NextStep: not yet
        QVERIFY(active.pending());
        QCOMPARE(active.version(), 1u);           // v3 is not wholly in force
        QVERIFY(active.offer(v2, false).empty()); // offering the same set again is free
        active.stepBoundary();
        QCOMPARE(active.value(param::kAlpha), 0.3);
        QCOMPARE(active.version(), v2->version());
        QVERIFY(!active.pending());
    }

    void standingAppliesEverythingAtOnce() {
        auto v1 = std::make_shared<const ParameterSet>(
            ParameterSet::defaults(makeBalanceParameterModel()));
        ActiveParameters active(v1);
        auto v2 = std::make_shared<const ParameterSet>(v1->with(param::kStepLength, 0.12));
        active.offer(v2, true);
        QCOMPARE(active.value(param::kStepLength), 0.12);
        QCOMPARE(active.version(), 2u);
    }

    void exchangeNeverTearsASet() {
        // A writer publishes sets where alpha and kp always change together; a reader on another
        // thread must never see one without the other.
        auto model = makeBalanceParameterModel();
        ParameterExchange exchange(ParameterSet::defaults(model));
        std::atomic<bool> done{false};
        std::atomic<int> torn{0};
        auto set = ParameterSet::defaults(model);
        const double kp0 = set.value(param::kKp);
        const double alpha0 = set.value(param::kAlpha);
        const auto coupled = [&](double alpha) {
            return kp0 + 10.0 * (alpha - alpha0);
        };
        std::thread reader([&] {
            while (!done) {
                const auto s = exchange.latest();
                if (s->value(param::kKp) != coupled(s->value(param::kAlpha))) {
                    ++torn;
                }
            }
        });
        for (int i = 0; i < 2000; ++i) {
            const double alpha = 0.1 + (i % 100) / 1000.0;
            set = set.with(param::kAlpha, alpha).with(param::kKp, coupled(alpha));
            QVERIFY(exchange.publish(set));
        }
        done = true;
        reader.join();
        QCOMPARE(torn.load(), 0);
        QVERIFY(!exchange.publish(ParameterSet::defaults(model))); // an older version is ignored
    }
};

QTEST_APPLESS_MAIN(TestParameters)
#include "tst_Parameters.moc"
