// The X_ZMP / X_CoM references (core/gait) against oracles that do not come from the code under
// test: the paper's Fig. 3 values, the sawtooth identity, the LIPM equation by finite
// differences, periodicity, the long-double oracle of tst_ReferenceOracle.h, and the printed
// series converging to the closed form.
#include "tst_ReferenceOracle.h"

#include "gait/ClosedFormReference.h"
#include "gait/Reference.h"
#include "gait/SeriesReference.h"

#include <QtTest>

#include <cmath>

using namespace zmp::gait;

namespace {

ReferenceParameters paper(ReferenceKind kind, int terms = 0) {
    ReferenceParameters p; // defaults: B = 0.07, b = 0.055, T0 = 1, omega = 6.02, DSP = 20
    p.kind = kind;
    p.alpha = 0.1;
    p.terms = terms;
    return p;
}

ReferenceSample world(const ReferenceParameters& p, double t) {
    return Reference(p).at(t).world;
}

// The unsmoothed shape of each kind, written from the paper's equations (eqs. 2, 4-5, 7-8):
// shift B*alpha*H, half range b*H.
zmp::test::ReferenceOracle oracleFor(const ReferenceParameters& p) {
    double alpha = p.alpha;
    double h = 1.0;
    if (p.kind == ReferenceKind::Fixed) {
        h = 0.0;
    } else if (p.kind == ReferenceKind::Kurt) {
        alpha = 0.0;
    } else if (p.kind == ReferenceKind::Proposed) {
        h = *p.constantH;
    }
    return {p.stepLength, p.stepTime, p.omega, p.dsp, p.stepLength * alpha * h, p.halfFoot * h};
}

// Times on a grid over several steps, negative ones included.
template <typename F> void forTimes(double from, double to, int count, F f) {
    for (int i = 0; i <= count; ++i) {
        f(from + (to - from) * i / count);
    }
}

struct MaxError {
    double zmp = 0.0;
    double com = 0.0;
};

MaxError seriesError(int terms) {
    const ReferenceParameters closed = paper(ReferenceKind::Kurt);
    const ReferenceParameters series = paper(ReferenceKind::Kurt, terms);
    const Reference exact(closed);
    const Reference cut(series);
    MaxError e;
    forTimes(-1.0, 2.0, 601, [&](double t) {
        const ReferenceSample a = exact.at(t).world;
        const ReferenceSample b = cut.at(t).world;
        e.zmp = std::max(e.zmp, std::fabs(a.zmp - b.zmp));
        e.com = std::max(e.com, std::fabs(a.com - b.com));
    });
    return e;
}

// Data rows for a test run on both evaluators: the closed form and a series of `terms` terms.
void bothEvaluators(int terms) {
    QTest::addColumn<int>("terms");
    QTest::newRow("closed form") << 0;
    QTest::newRow(qPrintable(QStringLiteral("series, %1 terms").arg(terms))) << terms;
}

} // namespace

class TestGaitReference : public QObject {
    Q_OBJECT
private slots:
    void paperFigure3Values_data() { bothEvaluators(1000); }
    void paperFigure3Values() {
        // Read off Fig. 3 (equations.md): B = 0.07, b = 0.055, T0 = 1, omega = 6.02, DSP = 20.
        QFETCH(int, terms);
        const ReferenceParameters kurt = paper(ReferenceKind::Kurt, terms);
        const double tol = 5e-5; // the figures are given to 0.1 mm
        QVERIFY(std::fabs(world(kurt, 0.05).zmp - -0.0495) < tol);
        QVERIFY(std::fabs(world(kurt, 0.25).zmp - -0.0275) < tol);
        QVERIFY(std::fabs(world(kurt, 0.25).com - -0.0232) < tol);
        QVERIFY(std::fabs(world(kurt, 1.05).zmp - 0.0205) < tol);
        // Eqs. 4-5: the shifted reference is Kurt's plus alpha*B = 0.007 m.
        const ReferenceParameters shifted = paper(ReferenceKind::Shifted, terms);
        QVERIFY(std::fabs(world(shifted, 0.25).zmp - (-0.0275 + 0.007)) < tol);
        QVERIFY(std::fabs(world(shifted, 0.25).com - (-0.0232 + 0.007)) < tol);
    }

    void sawtoothIdentityInSingleSupport() {
        // sum_{m>=1} sin(m x)/m = (pi - x)/2 on (0, 2 pi): without its double support ends,
        // eq. 2's ZMP runs linearly under foot k from k*B - b to k*B + b.
        const double b = 0.055, bigB = 0.07;
        const SeriesReference series(shapeOf(paper(ReferenceKind::Kurt)), 20000);
        for (int k = -1; k <= 2; ++k) {
            for (double tau = 0.2; tau <= 0.81; tau += 0.05) {
                const double expected = k * bigB - b + 2.0 * b * tau;
                const double got = series.at(k + tau).zmp;
                QVERIFY2(std::fabs(got - expected) < 1e-5,
                         qPrintable(QStringLiteral("k=%1 tau=%2: %3 vs %4")
                                        .arg(k)
                                        .arg(tau)
                                        .arg(got)
                                        .arg(expected)));
            }
        }
    }

    void closedFormMatchesOracle_data() {
        QTest::addColumn<double>("stepLength");
        QTest::addColumn<double>("stepTime");
        QTest::addColumn<double>("omega");
        QTest::addColumn<double>("dsp");
        QTest::newRow("paper, Fig. 3") << 0.07 << 1.0 << 6.02 << 20.0;
        QTest::newRow("long step, Table 2") << 0.12 << 2.9 << 6.02 << 20.0;
        QTest::newRow("wide double support") << 0.05 << 0.8 << 3.0 << 3.0;
        QTest::newRow("stiff pendulum") << 0.1 << 0.5 << 40.0 << 50.0;
    }
    void closedFormMatchesOracle() {
        QFETCH(double, stepLength);
        QFETCH(double, stepTime);
        QFETCH(double, omega);
        QFETCH(double, dsp);
        for (const ReferenceKind kind : kReferenceKinds) {
            ReferenceParameters p = paper(kind);
            p.stepLength = stepLength;
            p.stepTime = stepTime;
            p.omega = omega;
            p.dsp = dsp;
            p.constantH = 0.45;
            const auto oracle = oracleFor(p);
            const Reference reference(p);
            double zmpError = 0.0, comError = 0.0;
            forTimes(-2.3 * stepTime, 4.7 * stepTime, 2000, [&](double t) {
                const ReferenceSample s = reference.at(t).world;
                zmpError =
                    std::max(zmpError, std::fabs(static_cast<double>(s.zmp - oracle.zmp(t))));
                comError =
                    std::max(comError, std::fabs(static_cast<double>(s.com - oracle.com(t))));
            });
            QVERIFY2(zmpError < 1e-12 && comError < 1e-12,
                     qPrintable(QStringLiteral("%1: zmp %2 com %3")
                                    .arg(QString::fromUtf8(toString(kind).data()))
                                    .arg(zmpError)
                                    .arg(comError)));
        }
    }

    void seriesConvergesToClosedForm() {
        // The ZMP's coefficients fall as 1/n^2 (a continuous, piecewise-linear function), the
        // CoM's as 1/n^4: the worst error falls about 10x and 1000x per decade of terms.
        const MaxError e10 = seriesError(10);
        const MaxError e100 = seriesError(100);
        const MaxError e1000 = seriesError(1000);
        const MaxError e10000 = seriesError(10000);
        QVERIFY(e100.zmp < e10.zmp / 5 && e1000.zmp < e100.zmp / 5 && e10000.zmp < e1000.zmp / 5);
        QVERIFY(e100.com < e10.com / 100 && e1000.com < e100.com / 100);
        QVERIFY2(e10000.zmp < 1e-5, qPrintable(QString::number(e10000.zmp)));
        QVERIFY2(e10000.com < 1e-12, qPrintable(QString::number(e10000.com)));
        // And the truncated series is visibly not exact: the comparison is not vacuous.
        QVERIFY(e10.zmp > 1e-3);
    }

    void comSatisfiesTheLipm_data() { bothEvaluators(40); }
    void comSatisfiesTheLipm() {
        // x'' = omega^2 (x - p), x'' by central differences; away from p's corners by 2 h.
        QFETCH(int, terms);
        const double h = 1e-4;
        for (const ReferenceKind kind : kReferenceKinds) {
            ReferenceParameters p = paper(kind, terms);
            p.constantH = 0.45;
            const Reference r(p);
            const double window = r.clock().doubleSupportTime();
            double worst = 0.0;
            forTimes(-1.0, 2.0, 457, [&](double t) {
                const double s = r.at(t).gait.timeInStep;
                if (terms == 0 && (std::fabs(s) < 2 * h || std::fabs(s - window) < 2 * h ||
                                   std::fabs(s - p.stepTime) < 2 * h)) {
                    return;
                }
                const double x = r.at(t).world.com;
                const double accel =
                    (r.at(t + h).world.com - 2 * x + r.at(t - h).world.com) / (h * h);
                const double lipm = p.omega * p.omega * (x - r.at(t).world.zmp);
                worst = std::max(worst, std::fabs(accel - lipm));
            });
            QVERIFY2(worst < 2e-5, qPrintable(QString::number(worst)));
        }
    }

    void comIsSmoothAcrossDoubleSupportCorners() {
        // x' is continuous where p bends: one-sided slopes at the corners agree.
        const Reference r(paper(ReferenceKind::Kurt));
        const double h = 1e-6;
        for (const double corner : {-0.05, 0.05, 0.95, 1.05}) {
            const double left = (r.at(corner).world.com - r.at(corner - h).world.com) / h;
            const double right = (r.at(corner + h).world.com - r.at(corner).world.com) / h;
            QVERIFY2(std::fabs(left - right) < 1e-5, qPrintable(QString::number(left - right)));
            // ... while p's own slope jumps there (by J/T_ds = -0.4 m/s).
            const double pLeft = (r.at(corner).world.zmp - r.at(corner - h).world.zmp) / h;
            const double pRight = (r.at(corner + h).world.zmp - r.at(corner).world.zmp) / h;
            QVERIFY(std::fabs(std::fabs(pLeft - pRight) - 0.4) < 1e-6);
        }
    }

    void stepOnIsPeriodic() {
        // x(t + T0) = x(t) + B for both references, every kind.
        for (const ReferenceKind kind : kReferenceKinds) {
            ReferenceParameters p = paper(kind);
            p.constantH = 0.3;
            const Reference r(p);
            forTimes(-3.0, 3.0, 997, [&](double t) {
                const ReferenceSample a = r.at(t).world;
                const ReferenceSample b = r.at(t + p.stepTime).world;
                QVERIFY(std::fabs(b.zmp - a.zmp - p.stepLength) < 1e-12);
                QVERIFY(std::fabs(b.com - a.com - p.stepLength) < 1e-12);
            });
        }
    }

    void midSingleSupportIsAtTheOrigin() {
        // Kurt's references are 0 at t = T0/2, the middle of step 0's single support.
        for (const int terms : {0, 1000}) {
            const ReferenceSample s = world(paper(ReferenceKind::Kurt, terms), 0.5);
            QVERIFY(std::fabs(s.zmp) < 1e-15);
            QVERIFY(std::fabs(s.com) < 1e-15);
        }
    }

    void peakExcursionUnderTheFoot() {
        // The window trims the sawtooth: the ZMP reaches b (1 - 2/DSP) = 0.0495 m each side.
        const Reference r(paper(ReferenceKind::Kurt));
        double lowest = 1.0, highest = -1.0;
        forTimes(0.0, 1.0, 10000, [&](double t) {
            const Reference::Point pt = r.at(t);
            if (pt.gait.phase == Phase::Single) {
                lowest = std::min(lowest, pt.foot.zmp);
                highest = std::max(highest, pt.foot.zmp);
            }
        });
        // Sampled every 0.1 ms on a slope of 2b/T0 = 0.11 m/s: within 1.1e-5 m of the peaks.
        QVERIFY(std::fabs(highest - 0.0495) < 1.2e-5);
        QVERIFY(std::fabs(lowest + 0.0495) < 1.2e-5);
        // The peaks themselves, at the ends of single support (0.05 s and 0.95 s).
        QVERIFY(std::fabs(r.at(0.95 - 1e-12).foot.zmp - 0.0495) < 1e-12);
        QVERIFY(std::fabs(r.at(0.05).foot.zmp + 0.0495) < 1e-12);
    }

    void kindsAreSpecialCasesOfTheProposed_data() { bothEvaluators(200); }
    void kindsAreSpecialCasesOfTheProposed() {
        QFETCH(int, terms);
        ReferenceParameters proposed = paper(ReferenceKind::Proposed, terms);
        auto same = [](const ReferenceParameters& a, const ReferenceParameters& b) {
            const Reference ra(a), rb(b);
            bool equal = true;
            forTimes(-1.0, 2.0, 300, [&](double t) {
                const ReferenceSample x = ra.at(t).world, y = rb.at(t).world;
                equal =
                    equal && std::fabs(x.zmp - y.zmp) < 1e-15 && std::fabs(x.com - y.com) < 1e-15;
            });
            return equal;
        };
        proposed.constantH = 1.0; // H = 1: eqs. 7-8 become eqs. 4-5
        QVERIFY(same(proposed, paper(ReferenceKind::Shifted, terms)));
        proposed.constantH = 0.0; // H = 0: the fixed reference
        QVERIFY(same(proposed, paper(ReferenceKind::Fixed, terms)));
        proposed.constantH = 1.0;
        proposed.alpha = 0.0; // and without the shift, Kurt's (eq. 2)
        QVERIFY(same(proposed, paper(ReferenceKind::Kurt, terms)));
        // The robot's law at T_s = 2 s: H = -0.13 * 2 + 0.71 = 0.45.
        ReferenceParameters law = paper(ReferenceKind::Proposed, terms);
        law.swingTime = 2.0;
        proposed = law;
        proposed.constantH = 0.45;
        QVERIFY(same(law, proposed));
        // A sanity check on the check: different H are told apart.
        proposed.constantH = 0.46;
        QVERIFY(!same(law, proposed));
    }

    void fixedHoldsTheZmpAtTheFootCentre() {
        const Reference r(paper(ReferenceKind::Fixed));
        forTimes(-1.0, 3.0, 800, [&](double t) {
            const Reference::Point pt = r.at(t);
            if (pt.gait.phase == Phase::Single) {
                QVERIFY(std::fabs(pt.world.zmp - 0.07 * static_cast<double>(pt.gait.step)) < 1e-15);
                QVERIFY(std::fabs(pt.foot.zmp) < 1e-15);
            }
        });
    }

    void footFrameIsTheSupportFootsCentre() {
        // Shifted, single support: the foot-frame ZMP is centred on alpha*B = 0.007 m, and the
        // frames differ by the support foot's centre k*B.
        const Reference r(paper(ReferenceKind::Shifted));
        forTimes(-2.0, 3.0, 700, [&](double t) {
            const Reference::Point pt = r.at(t);
            const double centre = 0.07 * static_cast<double>(pt.gait.supportFoot);
            QVERIFY(std::fabs(pt.world.zmp - pt.foot.zmp - centre) < 1e-15);
            QVERIFY(std::fabs(pt.world.com - pt.foot.com - centre) < 1e-15);
            if (pt.gait.phase == Phase::Single) {
                QVERIFY(pt.foot.zmp > 0.007 - 0.0495 - 1e-12 &&
                        pt.foot.zmp < 0.007 + 0.0495 + 1e-12);
            }
        });
    }

    void doubleSupportAllStepLeavesTheRamp() {
        // DSP = 2: the window is one step long and every harmonic vanishes (sinc(m pi) = 0), so
        // ZMP = CoM = B/T0 (t - T0/2), the ramp of eq. 2.
        ReferenceParameters p = paper(ReferenceKind::Kurt);
        p.dsp = 2.0;
        const Reference r(p);
        forTimes(-1.0, 2.0, 300, [&](double t) {
            const ReferenceSample s = r.at(t).world;
            QVERIFY(std::fabs(s.zmp - 0.07 * (t - 0.5)) < 1e-14);
            QVERIFY(std::fabs(s.com - 0.07 * (t - 0.5)) < 1e-14);
        });
    }

    void termsChooseTheSeries() {
        // A 10-term series differs from the closed form by millimetres near a transition.
        const double closed = world(paper(ReferenceKind::Kurt), 0.05).zmp;
        const double series = world(paper(ReferenceKind::Kurt, 10), 0.05).zmp;
        QVERIFY(std::fabs(closed - series) > 1e-3);
        QCOMPARE(Reference(paper(ReferenceKind::Kurt, 10)).parameters().terms, 10);
    }

    void badParametersAreRefused() {
        ReferenceParameters p = paper(ReferenceKind::Kurt);
        p.halfFoot = -0.01;
        try {
            Reference r(p);
            QFAIL("a negative half foot length was accepted");
        } catch (const ParameterError& e) {
            QCOMPARE(e.problems().size(), std::size_t{1});
            QCOMPARE(e.problems().front().parameter, std::string("half-foot"));
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 Reference(paper(ReferenceKind::Kurt)).at(NAN));
    }
};

QTEST_APPLESS_MAIN(TestGaitReference)
#include "tst_GaitReference.moc"
