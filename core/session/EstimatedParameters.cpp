#include "session/EstimatedParameters.h"

#include "estimation/HLawFit.h"
#include "loop/BalanceParameters.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace zmp::session {
namespace {

std::string text(double v) {
    std::ostringstream out; // the classic locale: '.' whatever the user's is
    out << std::setprecision(4) << v;
    return out.str();
}

// The proposed reference (eqs. 7-8) is the one α and H shape together.
void chooseProposed(EstimatedParameters& out) {
    if (out.set.choice(loop::param::kReference) != "proposed") {
        out.set = out.set.withChoice(loop::param::kReference, "proposed");
        out.changes.push_back("reference: proposed (eqs. 7-8), the one shaped by α and H");
    }
}

// `value` into `name`, or why not into out.leftOut; true when put in.
bool put(EstimatedParameters& out, const char* name, double value, const std::string& what) {
    try {
        out.set = out.set.with(name, value);
        out.changes.push_back(what);
        return true;
    } catch (const loop::ParameterError& e) {
        out.leftOut.push_back(what + " not put in: " + e.what());
        return false;
    }
}

} // namespace

EstimatedParameters withEstimate(const loop::ParameterSet& pending,
                                 const estimation::SwingEstimate& estimate,
                                 OutOfRangeH outOfRange) {
    EstimatedParameters out{pending, {}, {}};
    bool alphaPut = false;
    if (estimate.alphaE) {
        alphaPut = put(out, loop::param::kAlpha, *estimate.alphaE,
                       "α = " + text(*estimate.alphaE) + " (α_e, eq. 9)");
    } else {
        out.leftOut.push_back("α left as it is: α_e (eq. 9) is undefined, every step's swing "
                              "range is zero");
    }
    bool hPut = false;
    const std::string problem = estimation::hPointProblem(estimate.hE);
    if (problem.empty()) {
        hPut =
            put(out, loop::param::kH, estimate.hE, "H = " + text(estimate.hE) + " (H_e, eq. 10)");
    } else if (outOfRange == OutOfRangeH::Clamp && std::isfinite(estimate.hE)) {
        const double h = std::clamp(estimate.hE, 0.0, 1.0); // as the law clamps (eq. 11)
        hPut = put(out, loop::param::kH, h,
                   "H = " + text(h) + " (H_e = " + text(estimate.hE) +
                       " clamped to [0, 1], as chosen)");
    } else {
        out.leftOut.push_back("H left as it is: H_e = " + text(estimate.hE) + ": " + problem);
    }
    if (alphaPut || hPut) {
        chooseProposed(out);
    }
    if (hPut && out.set.choice(loop::param::kHMode) != "constant") {
        out.set = out.set.withChoice(loop::param::kHMode, "constant");
        out.changes.push_back("H from: constant (the measured H, not the law)");
    }
    return out;
}

EstimatedParameters withHLaw(const loop::ParameterSet& pending, const gait::LinearHLaw& law) {
    EstimatedParameters out{pending, {}, {}};
    try {
        out.set = out.set.with(loop::param::kHSlope, law.slope)
                      .with(loop::param::kHIntercept, law.intercept);
    } catch (const loop::ParameterError& e) {
        out.set = pending;
        out.leftOut.push_back("the law H = " + text(law.slope) + "·T_s + " + text(law.intercept) +
                              " not put in: " + e.what());
        return out;
    }
    out.changes.push_back("H slope = " + text(law.slope) + " 1/s");
    out.changes.push_back("H intercept = " + text(law.intercept));
    chooseProposed(out);
    if (out.set.choice(loop::param::kHMode) != "law") {
        out.set = out.set.withChoice(loop::param::kHMode, "law");
        out.changes.push_back("H from: law (eq. 11's form)");
    }
    return out;
}

} // namespace zmp::session
