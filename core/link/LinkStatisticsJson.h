#pragma once
// The link statistics' one machine-readable form (docs/reliability.md, "The link"): the walk
// summary's "link" object and any other JSON output. One key per reason a frame was rejected.

#include "link/LinkStatistics.h"

#include <QJsonObject>

namespace zmp::link {

/// Counters as integers; times in seconds (null when not measured yet).
QJsonObject toJson(const LinkStatistics& statistics);

} // namespace zmp::link
