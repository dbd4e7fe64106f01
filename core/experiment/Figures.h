#pragma once
// The paper's figures as data (docs/results.md): Fig. 3 (the references and the CoM at the
// paper's values), Fig. 6 (the proposed reference over several swing times), and from recorded
// table2-style walks the equivalents of Figs. 10-12 (X_ZMP and X_ZMP_ref, the ankle, the designed
// and actual torso, the lateral angle). Drawn by widgets/FigurePlot; each also written as CSV,
// the numbers the picture shows.

#include <QString>

#include <string>
#include <vector>

namespace zmp::experiment {

struct FigureCurve {
    QString name; ///< the legend's and the CSV column's name, with its unit
    std::vector<double> x;
    std::vector<double> y;
};

struct FigureData {
    QString file; ///< the files' base name: "fig3-references"
    QString title;
    QString xTitle; ///< with its unit
    QString yTitle; ///< with its unit
    std::vector<FigureCurve> curves;

    /// One row per x of the first curve (all curves share their x): the x column named by
    /// xTitle, one column per curve; locale-free.
    QString csv() const;
};

/// Fig. 3 at the paper's values (equations.md: B 0.07 m, b 0.055 m, T0 1 s, ω_n 6.02 rad/s,
/// DSP 20, α 0.1, H by eq. 11 at T_s 2 s), world frame, 0-3 s: X_ZMP and X_CoM of the fixed,
/// Kurt's (eq. 2), the shifted (eqs. 4-5) and the proposed (eqs. 7-8) references.
FigureData figure3();
/// Fig. 6: the proposed reference's X_ZMP at the paper's values for T_s 1, 1.8, 2.4, 3 and 4 s
/// (H by eq. 11, clamped).
FigureData figure6();
/// Figs. 10-12 from the recorded walk at `sessionPath` (its walking samples, against the gait's
/// time), `tag` in the files' names ("B0.07-Ts2"). Throws session errors when it cannot be read.
std::vector<FigureData> walkFigures(const std::string& sessionPath, const QString& tag,
                                    const QString& caption);

} // namespace zmp::experiment
