#pragma once
// The options every experiment takes and their limits, one home for zmpctl experiment's command
// line and the console's Experiments dialogs (docs/cli.md): the same names, defaults and ranges,
// so that a value one refuses the other refuses too.

#include <QString>
#include <QStringList>

namespace zmp::experiment {

/// A number an experiment is asked for: its option's name (without "--"), its range and its
/// default.
struct NumberLimit {
    const char* option;
    double min;
    double max;
    double fallback;
};

inline constexpr NumberLimit kSeedsLimit{"seeds", 1, 1000, 1};
inline constexpr NumberLimit kStepsLimit{"steps", 1, 100, 4}; // the paper's four steps
/// The default is the processor's cores (workersDefault()).
inline constexpr NumberLimit kWorkersLimit{"workers", 1, 64, 1};
inline constexpr NumberLimit kStepLengthLimit{"step-length", 0.001, 0.15, 0.07}; // m
inline constexpr NumberLimit kSwingTimeLimit{"swing-time", 0.5, 10, 2.0};        // s
/// The sweep's grid axes (GridAxis: FROM:TO:N, N 1-50).
inline constexpr NumberLimit kAlphaGridLimit{"alpha", -1, 1, 0};
inline constexpr NumberLimit kHGridLimit{"h", 0, 1, 0};

/// The balance loop's controller choices (loop::makeBalanceParameterModel's, their one home).
QStringList balanceControllerNames();
/// The controllers an experiment walks with (the paper's SVR first, the default; then the PD,
/// none and the CoM-state PD).
inline const QStringList kControllerNames = balanceControllerNames();
/// The references Table 1 may track meanwhile (fixed, the default: the paper measured α and H
/// to design its proposed reference, so not with it).
inline const QStringList kTable1ReferenceNames{"fixed", "kurt", "shifted", "proposed"};

/// The processor's cores, at least one: the default number of walks at once.
int workersDefault();

/// `text` as a number within `limit`; throws ExperimentUsageError naming "--option" and the
/// text when it is not a number or out of range (nothing is clamped).
double parseNumber(const QString& text, const NumberLimit& limit);
/// The same for a whole number.
int parseCount(const QString& text, const NumberLimit& limit);
/// "FROM:TO:N" for a sweep's axis of `limit` (parseGridAxis).
struct GridAxis;
GridAxis parseGridOf(const QString& text, const NumberLimit& limit);

} // namespace zmp::experiment
