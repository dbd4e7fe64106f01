// What an estimate puts into a pending set (session::withEstimate, withHLaw): α = α_e and a
// constant H = H_e with the proposed reference, as the paper uses them; what cannot go in is left
// out with why, never clamped or dropped silently; an H_e outside [0, 1] only when chosen,
// clamped; a law whose slope or intercept is out of range puts nothing in. Oracle: the values
// given, and the parameter model's ranges (alpha -1..1, H 0..1, slope -10..10).
#include "loop/BalanceParameters.h"
#include "session/EstimatedParameters.h"

#include <QtTest>

using namespace zmp;

namespace {

loop::ParameterSet fixedReference() {
    return loop::ParameterSet::defaults(loop::makeBalanceParameterModel())
        .withChoice(loop::param::kReference, "fixed")
        .withChoice(loop::param::kHMode, "law");
}

estimation::SwingEstimate estimate(std::optional<double> alphaE, double hE) {
    return {alphaE, hE, 4, 0};
}

bool mentions(const std::vector<std::string>& lines, const char* text) {
    for (const std::string& line : lines) {
        if (line.find(text) != std::string::npos) {
            return true;
        }
    }
    return false;
}

} // namespace

class TestEstimatedParameters : public QObject {
    Q_OBJECT
private slots:
    void theEstimateAsThePaperUsesIt() {
        const auto out = session::withEstimate(fixedReference(), estimate(0.13, 0.48));
        QCOMPARE(out.set.value(loop::param::kAlpha), 0.13);
        QCOMPARE(out.set.value(loop::param::kH), 0.48);
        QCOMPARE(out.set.choice(loop::param::kReference), std::string("proposed"));
        QCOMPARE(out.set.choice(loop::param::kHMode), std::string("constant"));
        QCOMPARE(out.changes.size(), std::size_t{4}); // α, H, the reference, H from
        QVERIFY(out.leftOut.empty());
    }

    void whatCannotGoInIsLeftOutWithWhy() {
        const loop::ParameterSet before = fixedReference();
        // α_e undefined; H_e above 1 (the ZMP left the foot): H left as it was.
        auto out = session::withEstimate(before, estimate(std::nullopt, 1.3));
        QVERIFY(out.changes.empty());
        QCOMPARE(out.set.values().size(), before.values().size());
        QVERIFY(
            std::equal(out.set.values().begin(), out.set.values().end(), before.values().begin()));
        QVERIFY(mentions(out.leftOut, "undefined"));
        QVERIFY(mentions(out.leftOut, "left the foot"));
        // α_e outside α's range: refused with the range, H still goes in.
        out = session::withEstimate(before, estimate(5.5, 0.4));
        QCOMPARE(out.set.value(loop::param::kAlpha), before.value(loop::param::kAlpha));
        QCOMPARE(out.set.value(loop::param::kH), 0.4);
        QVERIFY(mentions(out.leftOut, "α = 5.5"));
    }

    void anHOutsideZeroOneOnlyWhenChosenClamped() {
        const auto left = session::withEstimate(fixedReference(), estimate(0.1, 1.3));
        QCOMPARE(left.set.value(loop::param::kH), fixedReference().value(loop::param::kH));
        QCOMPARE(left.set.choice(loop::param::kHMode), std::string("law")); // H not put in
        const auto chosen = session::withEstimate(fixedReference(), estimate(0.1, 1.3),
                                                  session::OutOfRangeH::Clamp);
        QCOMPARE(chosen.set.value(loop::param::kH), 1.0);
        QCOMPARE(chosen.set.choice(loop::param::kHMode), std::string("constant"));
        QVERIFY(mentions(chosen.changes, "clamped"));
    }

    void theLawsSlopeAndIntercept() {
        const auto out = session::withHLaw(fixedReference(), {-0.25, 1.0, 1.5});
        QCOMPARE(out.set.value(loop::param::kHSlope), -0.25);
        QCOMPARE(out.set.value(loop::param::kHIntercept), 1.0);
        QCOMPARE(out.set.choice(loop::param::kHMode), std::string("law"));
        QCOMPARE(out.set.choice(loop::param::kReference), std::string("proposed"));
        // Half a law is no law: an intercept out of range puts nothing in.
        const auto refused = session::withHLaw(fixedReference(), {-0.25, 12.0, 1.5});
        QVERIFY(refused.changes.empty());
        QCOMPARE(refused.set.value(loop::param::kHSlope),
                 fixedReference().value(loop::param::kHSlope));
        QCOMPARE(refused.set.choice(loop::param::kReference), std::string("fixed"));
        QCOMPARE(refused.leftOut.size(), std::size_t{1});
    }
};

QTEST_MAIN(TestEstimatedParameters)
#include "tst_EstimatedParameters.moc"
