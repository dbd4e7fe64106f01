#include "ExperimentWindow.h"

#include "FigurePlot.h"
#include "SweepHeatMap.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <qwt_plot.h>

#include <algorithm>

namespace zmp::widgets {

ExperimentWindow::ExperimentWindow(const QString& title, const QString& folder, QWidget* parent)
    : QWidget(parent, Qt::Window) {
    setObjectName(QStringLiteral("experimentWindow"));
    setWindowTitle(title);
    auto* layout = new QVBoxLayout(this);
    auto* twin = new QLabel(tr("On the twin (the built-in simulated robot), never on the "
                               "connected robot. Sessions: %1")
                                .arg(folder),
                            this);
    twin->setWordWrap(true);
    twin->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(twin);
    status_ = new QLabel(tr("Starting…"), this);
    status_->setObjectName(QStringLiteral("experimentStatus"));
    status_->setWordWrap(true);
    layout->addWidget(status_);
    auto* row = new QHBoxLayout;
    progress_ = new QProgressBar(this);
    progress_->setObjectName(QStringLiteral("experimentProgress"));
    progress_->setRange(0, 0); // busy until the walks are known
    progress_->setFormat(tr("%v of %m walks"));
    row->addWidget(progress_, 1);
    cancel_ = new QPushButton(tr("&Cancel"), this);
    cancel_->setObjectName(QStringLiteral("cancelExperimentButton"));
    connect(cancel_, &QPushButton::clicked, this, &ExperimentWindow::cancelRequested);
    row->addWidget(cancel_);
    layout->addLayout(row);

    auto* split = new QSplitter(Qt::Vertical, this);
    lines_ = new QPlainTextEdit(split);
    lines_->setObjectName(QStringLiteral("experimentLines"));
    lines_->setReadOnly(true);
    lines_->setMaximumBlockCount(10000); // a 50×50 sweep of 4 seeds is 10,000 walks
    tabs_ = new QTabWidget(split);
    tabs_->setObjectName(QStringLiteral("experimentTabs"));
    auto* page = new QWidget(tabs_);
    auto* pageLayout = new QVBoxLayout(page);
    table_ = new QTableWidget(page);
    table_->setObjectName(QStringLiteral("experimentTable"));
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    pageLayout->addWidget(table_, 1);
    notes_ = new QLabel(page);
    notes_->setObjectName(QStringLiteral("experimentNotes"));
    notes_->setWordWrap(true);
    notes_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    pageLayout->addWidget(notes_);
    tabs_->addTab(page, tr("Table"));
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 3);
    layout->addWidget(split, 1);
    resize(1000, 700);
}

QString ExperimentWindow::status() const {
    return status_->text();
}

void ExperimentWindow::setPlanned(int total) {
    total_ = total;
    progress_->setRange(0, total);
    status_->setText(tr("Walking: %1 walks").arg(total));
}

void ExperimentWindow::addProgress(const QString& line, int done, int total) {
    done_ = done;
    total_ = total;
    progress_->setRange(0, total);
    progress_->setValue(done);
    lines_->appendPlainText(line);
}

void ExperimentWindow::showCancelling() {
    cancel_->setEnabled(false);
    status_->setText(tr("Cancelling: the walks under way are put on hold…"));
}

void ExperimentWindow::showFailure(const QString& why) {
    cancel_->setEnabled(false);
    progress_->setRange(0, 1);
    status_->setText(tr("Not run: %1").arg(why));
}

void ExperimentWindow::showReport(const experiment::ExperimentReport& report, bool interrupted) {
    cancel_->setEnabled(false);
    progress_->setRange(0, std::max(total_, 1));
    progress_->setValue(done_);
    const int done = done_, total = total_;
    QString text = interrupted ? tr("Cancelled: %1 of %2 walks ended; the table holds those "
                                    "(the cells not walked say so)")
                                     .arg(done)
                                     .arg(total)
                               : tr("Finished: %1 walks").arg(done);
    if (!report.fileError.empty()) {
        text += tr("; not written: %1").arg(QString::fromStdString(report.fileError));
    }
    status_->setText(text);

    const experiment::TextTable& t = report.table;
    table_->setColumnCount(static_cast<int>(t.columns.size()));
    table_->setHorizontalHeaderLabels(t.columns);
    table_->setRowCount(static_cast<int>(t.rows.size()));
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        for (int c = 0; c < t.rows[r].size(); ++c) {
            table_->setItem(static_cast<int>(r), c, new QTableWidgetItem(t.rows[r][c]));
        }
    }
    table_->resizeColumnsToContents();
    notes_->setText(t.title + QStringLiteral("\n") + t.notes.join(QStringLiteral("\n")));

    if (report.sweep) {
        heatMap_ = makeSweepHeatMap(*report.sweep, tabs_);
        tabs_->addTab(heatMap_, tr("Heat map"));
        tabs_->setCurrentWidget(heatMap_);
    }
    for (const auto& figure : report.figures) {
        tabs_->addTab(makeFigurePlot(figure, tabs_), figure.file);
    }
    if (!report.figures.empty()) {
        tabs_->setCurrentIndex(1); // the first figure: the table only lists the files
    }
}

} // namespace zmp::widgets
