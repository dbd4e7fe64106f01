#include "widgets/ExperimentWindow.h"

#include "widgets/SweepHeatMap.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qwt_plot.h>

namespace zmp::widgets {

ExperimentWindow::ExperimentWindow(const QString& title, QWidget* parent)
    : QWidget(parent, Qt::Window)
    , status_(new QLabel(tr("Starting…"), this))
    , progress_(new QProgressBar(this))
    , cancel_(new QPushButton(tr("&Cancel"), this))
    , split_(new QSplitter(Qt::Vertical, this))
    , table_(new QTableWidget(this))
    , notes_(new QLabel(this))
    , sessions_(new QListWidget(this))
    , open_(new QPushButton(tr("&Replay session"), this)) {
    setObjectName("experimentWindow");
    setWindowTitle(title);
    status_->setObjectName("experimentStatus");
    status_->setWordWrap(true);
    progress_->setObjectName("experimentProgress");
    cancel_->setObjectName("experimentCancel");
    cancel_->setToolTip(tr("No further walk starts; the walk under way holds and its session "
                           "is closed"));
    table_->setObjectName("experimentTable");
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    notes_->setObjectName("experimentNotes");
    notes_->setWordWrap(true);
    notes_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    sessions_->setObjectName("experimentSessions");
    open_->setObjectName("experimentReplay");
    open_->setEnabled(false);

    auto* top = new QHBoxLayout;
    top->addWidget(progress_, 1);
    top->addWidget(cancel_);
    auto* results = new QWidget(this);
    auto* resultsLayout = new QVBoxLayout(results);
    resultsLayout->setContentsMargins(0, 0, 0, 0);
    resultsLayout->addWidget(table_, 1);
    resultsLayout->addWidget(notes_);
    auto* list = new QWidget(this);
    auto* listLayout = new QVBoxLayout(list);
    listLayout->setContentsMargins(0, 0, 0, 0);
    listLayout->addWidget(new QLabel(tr("Sessions (double-click to replay):"), list));
    listLayout->addWidget(sessions_, 1);
    listLayout->addWidget(open_, 0, Qt::AlignRight);
    split_->addWidget(results);
    split_->addWidget(list);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(status_);
    layout->addLayout(top);
    layout->addWidget(split_, 1);
    resize(1000, 700);

    connect(cancel_, &QPushButton::clicked, this, [this] {
        cancel_->setEnabled(false);
        status_->setText(tr("Cancelling: the walk under way holds…"));
        emit cancelRequested();
    });
    connect(sessions_, &QListWidget::itemActivated, this, &ExperimentWindow::openCurrent);
    connect(sessions_, &QListWidget::currentRowChanged, this,
            [this](int row) { open_->setEnabled(row >= 0); });
    connect(open_, &QPushButton::clicked, this, &ExperimentWindow::openCurrent);
}

void ExperimentWindow::showProgress(const QString& line, int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
    status_->setText(line);
}

void ExperimentWindow::showReport(const experiment::ExperimentReport& report) {
    cancel_->setEnabled(false);
    progress_->setValue(progress_->maximum());
    status_->setText(report.interrupted   ? tr("Cancelled: the table holds the walks that ended")
                     : report.status == 0 ? tr("Done: every walk walked")
                                          : tr("Done: not every walk walked (see the table)"));
    const auto& t = report.table;
    table_->clear();
    table_->setColumnCount(static_cast<int>(t.columns.size()));
    table_->setHorizontalHeaderLabels(t.columns);
    table_->setRowCount(static_cast<int>(t.rows.size()));
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        for (qsizetype c = 0; c < t.rows[r].size(); ++c) {
            table_->setItem(static_cast<int>(r), static_cast<int>(c),
                            new QTableWidgetItem(t.rows[r][c]));
        }
    }
    table_->resizeColumnsToContents();
    notes_->setText((QStringList{t.title} + t.notes).join(QLatin1Char('\n')));
    sessions_->clear();
    for (const auto& s : report.sessions) {
        sessions_->addItem(QString::fromStdString(s));
    }
    if (report.sweep) {
        heatMap_ = makeSweepHeatMap(*report.sweep, this);
        heatMap_->setMinimumHeight(300);
        split_->insertWidget(0, heatMap_);
    }
}

void ExperimentWindow::showFailure(const QString& why) {
    cancel_->setEnabled(false);
    status_->setText(tr("Refused: %1").arg(why));
}

void ExperimentWindow::openCurrent() {
    if (auto* item = sessions_->currentItem()) {
        emit openSessionRequested(item->text());
    }
}

} // namespace zmp::widgets
