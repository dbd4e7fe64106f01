#pragma once
// zmpctl svr: the actions and what they share (docs/cli.md, docs/controller.md).

#include "CliOptions.h"

#include "control/SvrFiles.h"

#include <QJsonValue>
#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>

namespace zmp::cli {

int runSvrTrain(const QStringList& arguments);
int runSvrPredict(const QStringList& arguments);
int runSvrInfo(const QStringList& arguments);

/// --model MODEL (required) and --scale FILE, for the actions that read a model.
void addModelOptions(CliParser& parser);
/// The model and its scaling those options name (UsageError without --model).
control::LoadedSvr loadModelOptions(const CliParser& parser);

/// Named values printed as aligned "name value" lines, or as one JSON object.
using SvrRecord = QList<QPair<QString, QJsonValue>>;
void printSvrRecord(const SvrRecord& record, bool json);

} // namespace zmp::cli
