#include "widgets/EstimateDialog.h"

#include "estimation/HLawFit.h"
#include "widgets/DecimalText.h"
#include "widgets/ParameterPanel.h"
#include "widgets/SessionEstimateText.h"

#include <QCheckBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace zmp::widgets {

EstimateDialog::EstimateDialog(ParameterPanel& parameters, QWidget* parent)
    : SessionAnalysisDialog(QStringLiteral("estimate"), tr("Estimate α and H"), parent)
    , parameters_(parameters) {
    QVBoxLayout* layout = content();
    auto* about = new QLabel(tr("α_e and H_e (eqs. 9-10) from the single-support phases of the "
                                "recorded walks, the ZMP normalised by each session's X_S; the "
                                "paper uses them as the α and H of its reference (eqs. 7-8)."),
                             this);
    about->setWordWrap(true);
    layout->insertWidget(0, about);

    table_ = new QTableWidget(0, NoteColumn + 1, this);
    table_->setObjectName("estimateTable");
    table_->setHorizontalHeaderLabels(
        {tr("Session"), tr("T_s (s)"), tr("Steps"), tr("α_e"), tr("H_e"), tr("Note")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->setVisible(false);
    connect(table_, &QTableWidget::itemSelectionChanged, this, &EstimateDialog::showPlan);
    layout->addWidget(table_, 1);

    clamp_ = new QCheckBox(tr("Put in an H_e outside [0, 1] anyway, clamped to [0, 1]"), this);
    clamp_->setObjectName("clampOutOfRangeH");
    clamp_->setToolTip(tr("An H_e above 1 means the measured ZMP left the foot: it measures no "
                          "H. Tick this only if you mean to use the clamped value."));
    connect(clamp_, &QCheckBox::toggled, this, &EstimateDialog::showPlan);
    layout->addWidget(clamp_);
    plan_ = new QLabel(this);
    plan_->setObjectName("estimatePlan");
    plan_->setWordWrap(true);
    layout->addWidget(plan_);
    use_ = finish(tr("Use (pending)"),
                  tr("Put α_e and H_e into the pending parameters; Apply sends them"));
    connect(use_, &QPushButton::clicked, this, &EstimateDialog::use);
    resize(760, 420);
    showPlan();
}

void EstimateDialog::setReading(const QStringList& paths) {
    estimates_ = {};
    table_->setRowCount(0);
    setMessage({});
    showReading(paths);
    showPlan();
}

void EstimateDialog::setEstimates(session::SessionEstimates estimates) {
    estimates_ = std::move(estimates);
    setMessage({});
    const auto& entries = estimates_.entries();
    const auto results = estimates_.results();
    setSources(tr("From %1 of %2 session(s): %3")
                   .arg(results.size())
                   .arg(entries.size())
                   .arg(sessionNames(entries)));
    const bool withPooled = entries.size() > 1 && estimates_.pooled();
    table_->setRowCount(static_cast<int>(entries.size()) + (withPooled ? 1 : 0));
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const auto& e = entries[i];
        fillRow(static_cast<int>(i), fileName(e.path), QString::fromStdString(e.path), e.result,
                e.result ? estimateNote(*e.result) : QString::fromStdString(e.error));
    }
    if (withPooled) {
        session::SessionEstimate all;
        all.estimate = *estimates_.pooled();
        fillRow(static_cast<int>(entries.size()), tr("All sessions"),
                tr("The steps of every session read, pooled"), all,
                QString::fromStdString(estimation::hPointProblem(all.estimate.hE)));
    }
    table_->resizeColumnsToContents();
    if (table_->rowCount() > 0) {
        table_->setCurrentCell(withPooled ? pooledRow() : 0, 0);
    }
    showPlan();
}

void EstimateDialog::fillRow(int row, const QString& name, const QString& tooltip,
                             const std::optional<session::SessionEstimate>& result,
                             const QString& note) {
    auto cell = [&](int column, const QString& text, const QString& tip = {}) {
        auto* item = new QTableWidgetItem(text);
        item->setToolTip(tip.isEmpty() ? text : tip);
        table_->setItem(row, column, item);
        return item;
    };
    cell(SessionColumn, name, tooltip);
    cell(NoteColumn, note);
    if (!result) {
        return;
    }
    const estimation::SwingEstimate& e = result->estimate;
    const auto ts = result->swingTime_s();
    cell(SwingTimeColumn, ts ? QString::number(*ts, 'f', 2) : QString());
    cell(StepsColumn, QString::number(e.steps));
    cell(AlphaColumn, e.alphaE ? decimalText(*e.alphaE, 4) : tr("undefined"),
         e.alphaE ? QString::number(*e.alphaE, 'g', 17) : QString());
    auto* h = cell(HColumn, decimalText(e.hE, 4), QString::number(e.hE, 'g', 17));
    if (!estimation::hPointProblem(e.hE).empty()) {
        h->setForeground(QColor(200, 30, 30)); // outside [0, 1]: the note says why
    }
}

int EstimateDialog::chosenRow() const {
    const QModelIndexList rows = table_->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.first().row();
}

int EstimateDialog::pooledRow() const {
    const auto rows = static_cast<std::size_t>(table_->rowCount());
    return rows > estimates_.entries().size() ? table_->rowCount() - 1 : -1;
}

std::optional<estimation::SwingEstimate> EstimateDialog::estimateAt(int row) const {
    const auto& entries = estimates_.entries();
    if (row >= 0 && static_cast<std::size_t>(row) < entries.size()) {
        const auto& result = entries[static_cast<std::size_t>(row)].result;
        return result ? std::optional(result->estimate) : std::nullopt;
    }
    return row >= 0 && row == pooledRow() ? estimates_.pooled() : std::nullopt;
}

std::optional<session::EstimatedParameters> EstimateDialog::planned() const {
    const auto estimate = estimateAt(chosenRow());
    if (!estimate) {
        return std::nullopt;
    }
    return session::withEstimate(parameters_.pendingSet(), *estimate,
                                 clamp_->isChecked() ? session::OutOfRangeH::Clamp
                                                     : session::OutOfRangeH::Leave);
}

void EstimateDialog::showPlan() {
    const auto estimate = estimateAt(chosenRow());
    clamp_->setEnabled(estimate && !estimation::hPointProblem(estimate->hE).empty());
    const auto plan = planned();
    use_->setEnabled(plan && !plan->changes.empty());
    if (!plan) {
        plan_->setText(table_->rowCount() == 0 ? QString() : tr("Choose a row with an estimate."));
        return;
    }
    plan_->setText(planText(*plan, tr("Use puts into the pending parameters")));
}

bool EstimateDialog::use() {
    const auto plan = planned();
    if (!plan) {
        setMessage(tr("Nothing to use: choose a row with an estimate."));
        return false;
    }
    const bool put = putPending(parameters_, *plan);
    showPlan();
    return put;
}

} // namespace zmp::widgets
