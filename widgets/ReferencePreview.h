#pragma once

#include "loop/ParameterSet.h"
#include "robot/RobotDescription.h"

#include <QPointF>
#include <QWidget>

#include <span>
#include <vector>

class QLabel;
class QwtPlot;
class QwtPlotCurve;

namespace zmp::widgets {

/// X_ZMP_ref and X_CoM_ref over two steps (world frame: footprint k is centred at k·B) for the
/// pending parameters, with the running ones faint behind, before anything is applied. The
/// curves come from core's own reference (loop::referenceParameters, gait::Reference: eqs. 2,
/// 4-5, 7-8), so the preview is what the loop will follow. Below it: the step time, the double
/// support, the half foot, the H in use (the law's value at T_s, eq. 11) and core's warnings
/// about the law's validity; a refused combination is shown instead of its curves.
class ReferencePreview : public QWidget {
    Q_OBJECT
public:
    enum class Curve { PendingZmp, PendingCom, RunningZmp, RunningCom };

    explicit ReferencePreview(const robot::RobotDescription& robot, QWidget* parent = nullptr);

    /// Draws `pending` (values in `running`'s model order) over `running`.
    void preview(const loop::ParameterSet& running, std::span<const double> pending);

    /// Why the pending values cannot make a reference (gait::ParameterError), or "".
    QString problem() const { return problem_; }
    /// Core's warnings for the pending values (the H law extrapolated or clamped).
    QStringList warnings() const { return warnings_; }
    /// The read-outs line (T0, T_ds, b, H).
    QString readout() const;
    /// The points drawn: (t in s, x in m).
    std::vector<QPointF> points(Curve curve) const;

    /// Samples drawn over the two steps.
    static constexpr int kSamples = 401;

private:
    QwtPlotCurve* curve(Curve c) const { return curves_[static_cast<int>(c)]; }
    /// Fills the two curves of one set; returns the reference's warnings; throws
    /// gait::ParameterError for values it refuses.
    std::vector<std::string> draw(const loop::ParameterModel& model, std::span<const double> values,
                                  Curve zmp, Curve com);

    robot::RobotDescription robot_;
    QwtPlot* plot_ = nullptr;
    std::vector<QwtPlotCurve*> curves_;
    QLabel* readout_ = nullptr;
    QLabel* warning_ = nullptr;
    QString problem_;
    QStringList warnings_;
};

} // namespace zmp::widgets
