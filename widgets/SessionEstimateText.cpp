#include "widgets/SessionEstimateText.h"

#include <QFileInfo>
#include <QObject>
#include <QStringList>

namespace zmp::widgets {
namespace {

QStringList texts(const std::vector<std::string>& lines) {
    QStringList out;
    for (const std::string& line : lines) {
        out << QString::fromStdString(line);
    }
    return out;
}

} // namespace

QString fileName(const std::string& path) {
    return QFileInfo(QString::fromStdString(path)).fileName();
}

QString sessionNames(std::span<const session::SessionEstimates::Entry> entries) {
    constexpr std::size_t kNamed = 6; // a line's worth
    QStringList names;
    for (std::size_t i = 0; i < entries.size() && i < kNamed; ++i) {
        names << fileName(entries[i].path);
    }
    if (entries.size() > kNamed) {
        names << QObject::tr("and %1 more").arg(entries.size() - kNamed);
    }
    return names.join(QStringLiteral(", "));
}

QString estimateNote(const session::SessionEstimate& e) {
    QStringList notes;
    if (const std::string problem = e.hProblem(); !problem.empty()) {
        notes << QObject::tr("H_e: %1").arg(QString::fromStdString(problem));
    }
    notes << texts(e.warnings());
    return notes.join(QStringLiteral("; "));
}

QString planText(const session::EstimatedParameters& plan, const QString& heading) {
    QStringList parts;
    if (!plan.changes.empty()) {
        parts << QStringLiteral("%1: %2.").arg(heading,
                                               texts(plan.changes).join(QStringLiteral(", ")));
    } else {
        parts << QObject::tr("Nothing to put in.");
    }
    for (const QString& left : texts(plan.leftOut)) {
        parts << left + QLatin1Char('.');
    }
    return parts.join(QLatin1Char(' '));
}

} // namespace zmp::widgets
