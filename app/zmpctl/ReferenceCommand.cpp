// zmpctl reference: the X_ZMP and X_CoM references (eqs. 2, 4-5, 7-8) sampled over time, as CSV.
#include "CliOptions.h"
#include "Command.h"

#include "gait/Reference.h"

#include <cfloat>
#include <cmath>
#include <cstdio>

namespace zmp::cli {
namespace {

using gait::ParameterRange;

QString key(const ParameterRange& range) {
    return QString::fromUtf8(range.key.data(), static_cast<qsizetype>(range.key.size()));
}

const QString& kConstantH = kConstantHOption;

QCommandLineOption numberOption(const ParameterRange& range, const QString& what,
                                const QString& fallback) {
    QString help = what;
    if (!fallback.isEmpty()) {
        help += QStringLiteral(" (default %1)").arg(fallback);
    }
    return {key(range), help, QStringLiteral("value")};
}

// The option as a finite number, or `fallback`; the library checks its range afterwards so
// that every range lives in one place (gait::limits).
double value(const CliParser& parser, const ParameterRange& range, double fallback) {
    return parser.number(key(range), fallback, -DBL_MAX, DBL_MAX);
}

QString problemText(const gait::ParameterProblem& p) {
    return QStringLiteral("--%1: %2")
        .arg(QString::fromStdString(p.parameter), QString::fromStdString(p.message));
}

[[noreturn]] void refuse(const gait::ParameterError& e) {
    QStringList lines;
    for (const auto& p : e.problems()) {
        lines << problemText(p);
    }
    throw UsageError(lines.join(QStringLiteral("; ")).toStdString());
}

void addOptions(CliParser& parser) {
    namespace l = gait::limits;
    parser.addOption({QStringLiteral("kind"),
                      QStringLiteral("Reference: fixed, kurt, shifted or proposed (required)."),
                      QStringLiteral("kind")});
    parser.addOption(numberOption(l::stepLength, QStringLiteral("Step length B, m"), "0.07"));
    parser.addOption(numberOption(l::halfFoot, QStringLiteral("Half foot length b, m"), "0.055"));
    parser.addOption(numberOption(l::stepTime, QStringLiteral("Step time T0, s"), "1"));
    parser.addOption(numberOption(l::omega, QStringLiteral("LIPM omega_n, rad/s"), "6.02"));
    parser.addOption(numberOption(
        l::comHeight,
        QStringLiteral("CoM height z_c, m: omega_n = sqrt(g/z_c), instead of --omega"), {}));
    parser.addOption(numberOption(l::gravity, QStringLiteral("g for --com-height, m/s^2"), "9.81"));
    parser.addOption(numberOption(l::dsp, QStringLiteral("Double support parameter DSP"), "20"));
    parser.addOption(numberOption(l::alpha, QStringLiteral("Shift parameter alpha"), "0.1"));
    parser.addOption(numberOption(l::swingTime, QStringLiteral("Swing time T_s, s"), "2"));
    parser.addOption({kConstantH,
                      QStringLiteral("Constant H in [0, 1], instead of the H law; "
                                     "--h H is the same"),
                      QStringLiteral("H")});
    parser.addOption(numberOption(l::hSlope, QStringLiteral("H law slope, 1/s"), "-0.13"));
    parser.addOption(numberOption(l::hIntercept, QStringLiteral("H law intercept"), "0.71"));
    parser.addOption(
        numberOption(l::hValidFrom, QStringLiteral("H law validity limit on T_s, s"), "1.5"));
    parser.addOption({key(l::terms),
                      QStringLiteral("Series terms N; 0 = the exact closed form (default 0)"),
                      QStringLiteral("N")});
    parser.addOption({QStringLiteral("duration"),
                      QStringLiteral("Time span from t = 0, s (default 3)"), QStringLiteral("s")});
    parser.addOption({QStringLiteral("rate"), QStringLiteral("Samples per second (default 1000)"),
                      QStringLiteral("Hz")});
    parser.addOption({QStringLiteral("frame"),
                      QStringLiteral("world, or foot: the support foot's frame (default world)"),
                      QStringLiteral("frame")});
    // A constant H (eq. 8 with H fixed) or the H law's line, not both; omega or the height.
    refuseConstantHWithLaw(parser);
    parser.addExclusive({key(l::omega), key(l::comHeight)});
}

gait::ReferenceParameters parameters(const CliParser& parser) {
    namespace l = gait::limits;
    if (!parser.isSet(QStringLiteral("kind"))) {
        throw UsageError("--kind is required: fixed, kurt, shifted or proposed");
    }
    gait::ReferenceParameters p;
    const QString kind = parser.choice(QStringLiteral("kind"), {},
                                       {QStringLiteral("fixed"), QStringLiteral("kurt"),
                                        QStringLiteral("shifted"), QStringLiteral("proposed")});
    p.kind = *gait::referenceKindFromString(kind.toStdString());
    p.stepLength = value(parser, l::stepLength, p.stepLength);
    p.halfFoot = value(parser, l::halfFoot, p.halfFoot);
    p.stepTime = value(parser, l::stepTime, p.stepTime);
    p.dsp = value(parser, l::dsp, p.dsp);
    p.alpha = value(parser, l::alpha, p.alpha);
    p.swingTime = value(parser, l::swingTime, p.swingTime);
    p.hLaw.slope = value(parser, l::hSlope, p.hLaw.slope);
    p.hLaw.intercept = value(parser, l::hIntercept, p.hLaw.intercept);
    p.hLaw.validFromSwingTime = value(parser, l::hValidFrom, p.hLaw.validFromSwingTime);
    p.terms =
        static_cast<int>(parser.integer(key(l::terms), 0, static_cast<long long>(l::terms.min),
                                        static_cast<long long>(l::terms.max)));
    if (parser.isSet(kConstantH)) {
        p.constantH = parser.number(kConstantH, 0.0, -DBL_MAX, DBL_MAX);
    }
    const bool height = parser.isSet(key(l::comHeight));
    if (!height && parser.isSet(key(l::gravity))) {
        throw UsageError("--gravity only goes with --com-height");
    }
    p.omega = value(parser, l::omega, p.omega);
    if (height) {
        p.omega =
            gait::lipmOmega(value(parser, l::comHeight, 0.0), value(parser, l::gravity, 9.81));
    }
    return p;
}

} // namespace

int runReference(const QStringList& arguments) {
    CliParser parser(QStringLiteral("reference"),
                     QStringLiteral("The X_ZMP and X_CoM references sampled from t = 0, as CSV "
                                    "t_s,x_zmp_m,x_com_m,step,phase (docs/reference.md)."));
    addOptions(parser);
    if (!parser.parse(renameConstantH(arguments))) {
        return Ok;
    }
    const double duration = parser.number(QStringLiteral("duration"), 3.0, 0.0, 3600.0);
    const double rate = parser.number(QStringLiteral("rate"), 1000.0, 1.0, 1.0e6);
    const bool foot =
        parser.choice(QStringLiteral("frame"), QStringLiteral("world"),
                      {QStringLiteral("world"), QStringLiteral("foot")}) == QLatin1String("foot");
    const double samples = std::floor(duration * rate + 1e-9) + 1.0;
    if (samples > 1.0e7) {
        throw UsageError("--duration times --rate asks for more than 10 million samples");
    }
    try {
        const gait::Reference reference(parameters(parser));
        for (const auto& w : reference.warnings()) {
            std::fprintf(stderr, "zmpctl reference: warning: %s\n", qPrintable(problemText(w)));
        }
        std::printf("t_s,x_zmp_m,x_com_m,step,phase\n");
        const auto count = static_cast<long long>(samples);
        for (long long i = 0; i < count; ++i) {
            const double t = static_cast<double>(i) / rate;
            const gait::Reference::Point pt = reference.at(t);
            const gait::ReferenceSample& s = foot ? pt.foot : pt.world;
            std::printf("%.10g,%.12g,%.12g,%lld,%s\n", t, s.zmp, s.com, pt.gait.step,
                        gait::toString(pt.gait.phase).data());
        }
    } catch (const gait::ParameterError& e) {
        refuse(e);
    }
    return Ok;
}

} // namespace zmp::cli
