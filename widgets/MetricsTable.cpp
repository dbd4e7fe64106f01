#include "widgets/MetricsTable.h"

#include <QHeaderView>
#include <QLocale>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace zmp::widgets {

namespace {

QTableWidgetItem* cell(const QString& text, double value = std::nan("")) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    if (!std::isnan(value))
        item->setData(Qt::UserRole, value); // the value itself, unrounded
    return item;
}

QString decimals(double v, int places) {
    return std::isfinite(v) ? QLocale::c().toString(v, 'f', places) : QStringLiteral("—");
}

} // namespace

MetricsTable::MetricsTable(QWidget* parent)
    : QWidget(parent)
    , table_(new QTableWidget(0, 4, this)) {
    setObjectName("metricsTable");
    table_->setObjectName("metricsGrid");
    table_->setHorizontalHeaderLabels({tr("step"), tr("samples"), tr("XN_RMS"), tr("NM_RMS (°)")});
    table_->horizontalHeaderItem(2)->setToolTip(
        tr("root mean square of (X_ZMP − X_ZMP_ref) / X_S over the step (eq. 12)"));
    table_->horizontalHeaderItem(3)->setToolTip(
        tr("root mean square of θ torso over the step, degrees (eq. 13)"));
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(table_);
}

session::WalkIndexes MetricsTable::walk() const {
    return session::walkIndexes(steps_);
}

void MetricsTable::beginWalk() {
    steps_.clear();
    table_->setRowCount(0);
}

void MetricsTable::addStep(int step, double xnRms, double nmRmsDeg, qulonglong samples) {
    steps_.push_back({step, static_cast<std::size_t>(samples), xnRms, nmRmsDeg});
    // The mean stays the last row: the step goes in before it.
    const int row = static_cast<int>(steps_.size()) - 1;
    if (table_->rowCount() <= row)
        table_->setRowCount(row + 1);
    table_->setItem(row, 0, cell(QString::number(step)));
    table_->setItem(row, 1, cell(QString::number(samples)));
    table_->setItem(row, 2, cell(decimals(xnRms, 3), xnRms));
    table_->setItem(row, 3, cell(decimals(nmRmsDeg, 2), nmRmsDeg));
    showMean();
    table_->scrollToBottom();
}

void MetricsTable::showMean() {
    const session::WalkIndexes w = walk();
    const int row = static_cast<int>(steps_.size());
    table_->setRowCount(row + 1);
    std::size_t samples = 0;
    for (const auto& s : steps_) {
        samples += s.samples;
    }
    QFont bold = font();
    bold.setBold(true);
    auto* label = cell(row == 1 ? tr("walk (1 step)") : tr("walk (%1 steps)").arg(row));
    table_->setItem(row, 0, label);
    table_->setItem(row, 1, cell(QString::number(samples)));
    table_->setItem(row, 2, cell(decimals(w.xnRms, 3), w.xnRms));
    table_->setItem(row, 3, cell(decimals(w.nmRms_deg, 2), w.nmRms_deg));
    for (int c = 0; c < 4; ++c) {
        table_->item(row, c)->setFont(bold);
    }
}

} // namespace zmp::widgets
