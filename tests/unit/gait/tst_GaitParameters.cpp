// Reference parameters (core/gait): every value validated with a message naming it and its
// range, the H law (eq. 11) and its warnings, the kinds' names, omega_n from z_c and g.
#include "gait/HLaw.h"
#include "gait/ReferenceParameters.h"

#include <QtTest>

#include <cmath>
#include <functional>

using namespace zmp::gait;

namespace {

using Severity = ParameterProblem::Severity;

std::vector<ParameterProblem> only(const std::vector<ParameterProblem>& all, Severity severity) {
    std::vector<ParameterProblem> some;
    for (const ParameterProblem& p : all) {
        if (p.severity == severity) {
            some.push_back(p);
        }
    }
    return some;
}

} // namespace

Q_DECLARE_METATYPE(std::function<void(ReferenceParameters&)>)

class TestGaitParameters : public QObject {
    Q_OBJECT
private slots:
    void defaultsAreThePapersAndValid() {
        const ReferenceParameters p;
        QCOMPARE(p.stepLength, 0.07);
        QCOMPARE(p.halfFoot, 0.055);
        QCOMPARE(p.omega, 6.02);
        QCOMPARE(p.dsp, 20.0);
        QVERIFY(checkParameters(p).empty()); // T_s = 2 s: inside the law's validity
        QVERIFY(std::fabs(p.h() - 0.45) < 1e-15);
    }

    void badValuesAreNamed_data() {
        using Edit = std::function<void(ReferenceParameters&)>;
        QTest::addColumn<Edit>("edit");
        QTest::addColumn<QString>("key");
        QTest::addColumn<QString>("words");
        QTest::newRow("negative B") << Edit([](auto& p) { p.stepLength = -0.01; }) << "step-length"
                                    << "step length B = -0.01 m is out of range [0, 1] m";
        QTest::newRow("NaN b") << Edit([](auto& p) { p.halfFoot = NAN; }) << "half-foot"
                               << "half foot length b is not a finite number";
        QTest::newRow("zero T0") << Edit([](auto& p) { p.stepTime = 0.0; }) << "step-time"
                                 << "step time T0 = 0 s is out of range [0.05, 60] s";
        QTest::newRow("infinite omega") << Edit([](auto& p) { p.omega = INFINITY; }) << "omega"
                                        << "omega_n is not a finite number";
        QTest::newRow("DSP below 2") << Edit([](auto& p) { p.dsp = 1.0; }) << "dsp"
                                     << "DSP = 1 is out of range [2, 1000000]";
        QTest::newRow("alpha 2") << Edit([](auto& p) { p.alpha = 2.0; }) << "alpha"
                                 << "shift parameter alpha = 2 is out of range [-1, 1]";
        QTest::newRow("negative T_s") << Edit([](auto& p) { p.swingTime = -1.0; }) << "swing-time"
                                      << "swing time T_s = -1 s";
        QTest::newRow("H above 1") << Edit([](auto& p) { p.constantH = 1.5; }) << "h"
                                   << "amplitude parameter H = 1.5 is out of range [0, 1]";
        QTest::newRow("NaN slope") << Edit([](auto& p) { p.hLaw.slope = NAN; }) << "h-slope"
                                   << "H law slope is not a finite number";
        QTest::newRow("huge intercept")
            << Edit([](auto& p) { p.hLaw.intercept = 11.0; }) << "h-intercept"
            << "H law intercept = 11";
        QTest::newRow("negative terms") << Edit([](auto& p) { p.terms = -1; }) << "terms"
                                        << "series terms N = -1";
    }
    void badValuesAreNamed() {
        QFETCH(std::function<void(ReferenceParameters&)>, edit);
        QFETCH(QString, key);
        QFETCH(QString, words);
        ReferenceParameters p;
        edit(p);
        const auto errors = only(checkParameters(p), Severity::Error);
        QCOMPARE(errors.size(), std::size_t{1});
        QCOMPARE(QString::fromStdString(errors.front().parameter), key);
        QVERIFY2(QString::fromStdString(errors.front().message).contains(words),
                 errors.front().message.c_str());
        QVERIFY_THROWS_EXCEPTION(ParameterError, requireValid(p));
    }

    void everyErrorIsListed() {
        ReferenceParameters p;
        p.stepLength = 5.0;
        p.dsp = 0.5;
        try {
            requireValid(p);
            QFAIL("accepted");
        } catch (const ParameterError& e) {
            QCOMPARE(e.problems().size(), std::size_t{2});
            const std::string what = e.what();
            QVERIFY(what.find("step length B") != std::string::npos);
            QVERIFY(what.find("DSP") != std::string::npos);
        }
    }

    void hLawWarnings() {
        ReferenceParameters p; // proposed, H from the law
        p.swingTime = 1.2;     // below eq. 11's validity limit
        auto warnings = requireValid(p);
        QCOMPARE(warnings.size(), std::size_t{1});
        QCOMPARE(warnings.front().parameter, std::string("swing-time"));
        QVERIFY(warnings.front().message.find("1.5 s") != std::string::npos);

        p.swingTime = 6.0; // the line is at -0.07: clamped to 0
        warnings = requireValid(p);
        QCOMPARE(warnings.size(), std::size_t{1});
        QVERIFY(warnings.front().message.find("clamped to 0") != std::string::npos);
        QCOMPARE(p.h(), 0.0);

        p.swingTime = 1.2;
        p.constantH = 0.8; // a constant H: the law is not used, so no warning
        QVERIFY(requireValid(p).empty());
        p.constantH.reset();
        p.kind = ReferenceKind::Kurt; // nor for the other kinds
        QVERIFY(requireValid(p).empty());
    }

    void robotHLaw() {
        const LinearHLaw law; // eq. 11
        QVERIFY(std::fabs(law(1.8) - 0.476) < 1e-12);
        QVERIFY(std::fabs(law(2.4) - 0.398) < 1e-12);
        QCOMPARE(law(0.0), 0.71);
        QCOMPARE(law(10.0), 0.0);
        // The paper: "for T_s higher than 5.46 s the value of H_e is zero".
        QVERIFY(std::fabs(*law.zeroSwingTime() - 5.46) < 0.005);
        const LinearHLaw rising{0.5, 0.8, 0.0};
        QCOMPARE(rising(1.0), 1.0); // clamped to 1
        QVERIFY(!LinearHLaw({0.0, 0.3, 0.0}).zeroSwingTime());
    }

    void kindNames() {
        for (const ReferenceKind kind : kReferenceKinds) {
            QVERIFY(referenceKindFromString(toString(kind)) == kind);
        }
        QCOMPARE(toString(ReferenceKind::Kurt), std::string_view("kurt"));
        QCOMPARE(toString(ReferenceKind::Proposed), std::string_view("proposed"));
        QVERIFY(!referenceKindFromString("Kurt"));
        QVERIFY(!referenceKindFromString(""));
    }

    void omegaFromComHeight() {
        // The paper: z_c of about 0.27 m gives omega_n = 6.02 rad/s.
        const double omega = lipmOmega(0.27, 9.81);
        QVERIFY(std::fabs(omega * omega * 0.27 - 9.81) < 1e-12);
        QVERIFY(std::fabs(omega - 6.02) < 0.01);
        try {
            lipmOmega(-0.27, 9.81);
            QFAIL("a negative CoM height was accepted");
        } catch (const ParameterError& e) {
            QCOMPARE(e.problems().front().parameter, std::string("com-height"));
        }
        QVERIFY_THROWS_EXCEPTION(ParameterError, lipmOmega(100.0, 0.5)); // omega 0.07 < 0.1
    }
};

QTEST_APPLESS_MAIN(TestGaitParameters)
#include "tst_GaitParameters.moc"
