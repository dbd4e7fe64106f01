#include "gait/ReferenceParameters.h"

#include <cmath>

namespace zmp::gait {
namespace {

void check(std::vector<ParameterProblem>& problems, const ParameterRange& range, double value) {
    if (auto problem = checkRange(range, value)) {
        problems.push_back(std::move(*problem));
    }
}

void warn(std::vector<ParameterProblem>& problems, const ParameterRange& range,
          std::string message) {
    problems.push_back(
        {ParameterProblem::Severity::Warning, std::string(range.key), std::move(message)});
}

// The H law's own doubts: an extrapolation below its validity limit, or a clamped value.
void checkHLawUse(std::vector<ParameterProblem>& problems, const ReferenceParameters& p) {
    const LinearHLaw& law = p.hLaw;
    if (p.swingTime < law.validFromSwingTime) {
        warn(problems, limits::swingTime,
             "swing time T_s = " + withUnit(p.swingTime, "s") +
                 " is below the H law's validity limit " + withUnit(law.validFromSwingTime, "s") +
                 "; H(T_s) is extrapolated");
    }
    const double line = law.line(p.swingTime);
    if (line < 0.0 || line > 1.0) {
        warn(problems, limits::swingTime,
             "H law gives " + withUnit(line, {}) + " at T_s = " + withUnit(p.swingTime, "s") +
                 ", clamped to " + withUnit(law(p.swingTime), {}));
    }
}

} // namespace

std::vector<ParameterProblem> checkParameters(const ReferenceParameters& p) {
    std::vector<ParameterProblem> problems;
    check(problems, limits::stepLength, p.stepLength);
    check(problems, limits::halfFoot, p.halfFoot);
    check(problems, limits::stepTime, p.stepTime);
    check(problems, limits::omega, p.omega);
    check(problems, limits::dsp, p.dsp);
    check(problems, limits::alpha, p.alpha);
    check(problems, limits::swingTime, p.swingTime);
    if (p.constantH) {
        check(problems, limits::constantH, *p.constantH);
    }
    check(problems, limits::hSlope, p.hLaw.slope);
    check(problems, limits::hIntercept, p.hLaw.intercept);
    check(problems, limits::hValidFrom, p.hLaw.validFromSwingTime);
    check(problems, limits::terms, p.terms);
    const bool usesLaw = p.kind == ReferenceKind::Proposed && !p.constantH;
    if (usesLaw && problems.empty()) {
        checkHLawUse(problems, p);
    }
    return problems;
}

std::vector<ParameterProblem> requireValid(const ReferenceParameters& p) {
    return throwOnErrors(checkParameters(p));
}

double lipmOmega(double comHeight, double gravity) {
    std::vector<ParameterProblem> problems;
    check(problems, limits::comHeight, comHeight);
    check(problems, limits::gravity, gravity);
    if (problems.empty()) {
        const double omega = std::sqrt(gravity / comHeight);
        check(problems, limits::omega, omega);
        if (problems.empty()) {
            return omega;
        }
    }
    throw ParameterError(std::move(problems));
}

} // namespace zmp::gait
