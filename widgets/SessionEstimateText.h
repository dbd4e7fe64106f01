#pragma once
// How the estimate dialog and the H-law editor word sessions and what they put in: one wording.

#include "session/EstimatedParameters.h"
#include "session/SessionEstimates.h"

#include <QString>

#include <span>
#include <string>

namespace zmp::widgets {

/// The file name of a session's path (the path itself goes in tooltips).
QString fileName(const std::string& path);
/// "a.db, b.db, c.db" (the first few, then "and N more").
QString sessionNames(std::span<const session::SessionEstimates::Entry> entries);
/// Why an estimate deserves a second look: an H_e outside [0, 1] and why, samples left out or
/// beyond X_S; "" when none.
QString estimateNote(const session::SessionEstimate& e);
/// `heading`: the changes; then what is left out and why.
QString planText(const session::EstimatedParameters& plan, const QString& heading);

} // namespace zmp::widgets
