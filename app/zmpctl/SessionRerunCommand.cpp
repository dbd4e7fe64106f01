// zmpctl session rerun: a recorded walk's sensor frames through a fresh pipeline with other
// parameters (loop::WhatIfRun, open loop), both walks' indexes (eqs. 12-13) side by side, and
// the re-run recorded as a session that names its source.
#include "CliOptions.h"
#include "Command.h"
#include "SessionRerunRecording.h"
#include "SessionSubcommands.h"
#include "WalkOptions.h"

#include "loop/BalanceParameters.h"
#include "loop/WhatIfRun.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

namespace zmp::cli {

namespace {

const QString kRecordOption = QStringLiteral("record");

/// The parameters the command line fixes for the re-run (each checked against its range).
loop::RerunSettings settingsFrom(const CliParser& parser, const loop::ParameterModel& model) {
    loop::RerunSettings settings;
    const auto choiceOf = [&](const char* name) {
        const auto& spec = model.specs()[model.indexOf(name)];
        QStringList names;
        for (const auto& c : spec.choices) {
            names << QString::fromStdString(c);
        }
        if (parser.isSet(QString::fromLatin1(name))) {
            settings.choices[name] =
                parser.choice(QString::fromLatin1(name), QString(), names).toStdString();
        }
    };
    const auto numberOf = [&](const char* name, const QString& option) {
        if (parser.isSet(option)) {
            const auto& spec = model.specs()[model.indexOf(name)];
            settings.values[name] = parser.number(option, spec.defaultValue, spec.min, spec.max);
        }
    };
    choiceOf(loop::param::kReference);
    choiceOf(loop::param::kController);
    numberOf(loop::param::kAlpha, QStringLiteral("alpha"));
    numberOf(loop::param::kH, kConstantHOption);
    numberOf(loop::param::kHSlope, QStringLiteral("h-slope"));
    numberOf(loop::param::kHIntercept, QStringLiteral("h-intercept"));
    if (parser.isSet(kConstantHOption)) {
        settings.choices[loop::param::kHMode] = "constant";
    } else if (parser.isSet(QStringLiteral("h-slope")) ||
               parser.isSet(QStringLiteral("h-intercept"))) {
        settings.choices[loop::param::kHMode] = "law";
    }
    return settings;
}

QJsonObject indexesJson(const session::WalkIndexes& w) {
    return QJsonObject{{"steps_done", static_cast<qint64>(w.steps.size())},
                       {"xn_rms", jsonNumber(w.xnRms)},
                       {"nm_rms", jsonNumber(w.nmRms_deg)}};
}

} // namespace

int runSessionRerun(const QStringList& arguments) {
    auto model = loop::makeBalanceParameterModel();
    CliParser parser(
        QStringLiteral("session rerun"),
        QStringLiteral("Re-runs a recorded walk's sensor frames through a fresh balance pipeline "
                       "with other parameters. Open loop: the robot's motion is the recorded "
                       "one. Prints both walks' XN_RMS and NM_RMS (eqs. 12-13). Exit codes: 0 "
                       "done, 2 bad input (the file, an option, a value out of range, a "
                       "recording that cannot be re-run), 5 a file error."));
    QList<QCommandLineOption> options = {
        {QStringLiteral("reference"),
         QStringLiteral("The ZMP reference: fixed, kurt, shifted or proposed."),
         QStringLiteral("kind")},
        {QStringLiteral("alpha"), QStringLiteral("Alpha of the shifted and proposed references."),
         QStringLiteral("a")},
        {kConstantHOption, QStringLiteral("A constant H (eqs. 7-8)."), QStringLiteral("h")},
        {QStringLiteral("h-slope"), QStringLiteral("The H law's slope (eq. 11), 1/s."),
         QStringLiteral("s")},
        {QStringLiteral("h-intercept"), QStringLiteral("The H law's intercept (eq. 11)."),
         QStringLiteral("i")},
        {QStringLiteral("controller"), QStringLiteral("pd, svr, none or com."),
         QStringLiteral("kind")},
        {QStringLiteral("model"),
         QStringLiteral("SVR model for the svr controller (default: the shipped one)."),
         QStringLiteral("file")},
        {QStringLiteral("scaling"), QStringLiteral("svm-scale -s file of the model's features."),
         QStringLiteral("file")},
        {QStringLiteral("robot"), QStringLiteral("Robot description (default: the paper's robot)."),
         QStringLiteral("file.json")},
        {kRecordOption, QStringLiteral("Record the re-run as a session (a new file)."),
         QStringLiteral("out.db")},
        {kJsonOption, QStringLiteral("One JSON object.")},
    };
    refuseConstantHWithLaw(parser);
    if (!parseSub(parser, renameConstantH(arguments), options)) {
        return Ok;
    }
    if (parser.isSet(QStringLiteral("scaling")) && !parser.isSet(QStringLiteral("model"))) {
        throw UsageError("--scaling goes with --model");
    }
    const QString source = parser.positional().at(1);
    if (parser.isSet(kRecordOption)) {
        refuseRecordOverSource(parser.value(kRecordOption), source);
    }
    loop::RerunSettings settings = settingsFrom(parser, *model);
    const robot::RobotDescription robot = robotFrom(parser);
    session::SessionReader reader = openSession(parser);
    if (!reader.metadata().robotId.empty() && reader.metadata().robotId != robot.name) {
        throw UsageError(reader.path() + ": recorded with the robot '" +
                         printable(reader.metadata().robotId) + "', not '" + robot.name +
                         "': give its description with --robot FILE");
    }
    std::optional<loop::WhatIfRun> rerun;
    try {
        rerun.emplace(reader, robot, settings);
        if (parser.isSet(QStringLiteral("model")) || rerun->usesSvr()) {
            rerun->setSvr(svrFrom(parser)); // the default model without --model
        }
    } catch (const loop::RerunError& e) {
        throw UsageError(e.what());
    } catch (const session::SessionError& e) {
        throwAsExitCode(e);
    }
    const std::string parameters = rerun->initialParameters();
    const std::string recordedParameters = reader.parameterSets().front().parameters;
    const auto summary = reader.recordingSummary();
    const std::string ended = summary ? summary->ended : std::string("unknown");

    std::optional<RerunRecording> recording;
    QJsonObject settingsJson;
    for (const auto& [name, value] : settings.values) {
        settingsJson.insert(QString::fromStdString(name), value);
    }
    for (const auto& [name, choice] : settings.choices) {
        settingsJson.insert(QString::fromStdString(name), QString::fromStdString(choice));
    }
    const std::string settingsText =
        QJsonDocument(settingsJson).toJson(QJsonDocument::Compact).toStdString();
    if (parser.isSet(kRecordOption)) {
        recording.emplace(localPath(parser.value(kRecordOption)), reader, parameters, settingsText);
        session::SessionEvent note;
        note.kind = session::SessionEvent::Kind::System;
        note.time_ns = reader.timeOrigin_ns();
        note.text = "open-loop re-run of " + reader.path() + " with " + settingsText +
                    ": the robot's motion is the recorded one";
        recording->add(note);
        for (const auto& e : reader.events()) {
            if (e.kind != session::SessionEvent::Kind::Parameter) {
                recording->add(e); // what happened to the robot happened in the re-run too
            }
        }
    }
    loop::RerunResult result;
    try {
        result = rerun->run([&](const loop::RerunSample& s) {
            if (recording) {
                recording->add(s.rerun);
            }
            return true;
        });
        if (recording) {
            recording->finish(result.parameterSets, ended);
        }
    } catch (const loop::RerunError& e) {
        throw UsageError(e.what());
    } catch (const session::SessionError& e) {
        if (recording && e.kind() == session::SessionError::Kind::Io) {
            throw IoFailure(std::string("--record: ") + e.what());
        }
        throwAsExitCode(e);
    }
    for (const std::string& warning : result.warnings) {
        std::fprintf(stderr, "zmpctl session rerun: warning: %s\n", printable(warning).c_str());
    }

    const auto& rec = result.recorded.steps;
    const auto& re = result.rerun.steps;
    if (parser.isSet(kJsonOption)) {
        QJsonArray perStep;
        for (std::size_t i = 0; i < re.size(); ++i) {
            QJsonObject step{{"step", re[i].step},
                             {"samples", static_cast<qint64>(re[i].samples)},
                             {"xn_rms", jsonNumber(re[i].xnRms)},
                             {"nm_rms", jsonNumber(re[i].nmRms_deg)}};
            if (i < rec.size()) {
                step.insert(QStringLiteral("recorded_xn_rms"), jsonNumber(rec[i].xnRms));
                step.insert(QStringLiteral("recorded_nm_rms"), jsonNumber(rec[i].nmRms_deg));
            }
            perStep.append(step);
        }
        const auto parse = [](const std::string& json) {
            return QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
        };
        printJson(QJsonObject{
            {"open_loop", true},
            {"source", QString::fromStdString(reader.path())},
            {"ended", QString::fromStdString(ended)},
            {"reason", QStringLiteral("open-loop re-run of the recorded walk")},
            {"steps_done", static_cast<qint64>(re.size())},
            {"xn_rms", jsonNumber(result.rerun.xnRms)},
            {"nm_rms", jsonNumber(result.rerun.nmRms_deg)},
            {"per_step", perStep},
            {"link", QJsonValue()},       // no link: the frames are the recording's
            {"latency_us", QJsonValue()}, // nothing was sent
            {"recorded", indexesJson(result.recorded)},
            {"samples", static_cast<qint64>(result.samples)},
            {"identical_samples", static_cast<qint64>(result.identicalSamples)},
            {"period_s", result.period_s},
            {"period_source", QString::fromStdString(result.periodSource)},
            {"sensor_x_m", result.sensorX_m},
            {"settings", settingsJson},
            {"parameters", parse(parameters)},
            {"recorded_parameters", parse(recordedParameters)},
            {"record", recording ? QJsonValue(parser.value(kRecordOption)) : QJsonValue()},
        });
        return Ok;
    }
    std::printf("open loop: the robot's motion is the recorded one; only what the pipeline "
                "computes is re-run\n");
    std::printf("source       %s\n", printable(reader.path()).c_str());
    std::printf("changed      %s\n", settingsJson.isEmpty() ? "nothing (the recorded parameters)"
                                                            : settingsText.c_str());
    std::printf("period       %s s (%s)\n", qPrintable(number(result.period_s)),
                result.periodSource.c_str());
    std::printf("samples      %llu, %llu with the recorded correction and commands bit for bit\n",
                static_cast<unsigned long long>(result.samples),
                static_cast<unsigned long long>(result.identicalSamples));
    std::printf("             recorded     re-run\n");
    std::printf("steps        %-12zu %zu\n", rec.size(), re.size());
    std::printf("XN_RMS       %-12.4f %.4f\n", result.recorded.xnRms, result.rerun.xnRms);
    std::printf("NM_RMS       %-12.3f %.3f deg\n", result.recorded.nmRms_deg,
                result.rerun.nmRms_deg);
    for (std::size_t i = 0; i < re.size(); ++i) {
        const double rx = i < rec.size() ? rec[i].xnRms : std::nan("");
        std::printf("  step %-6d %-12.4f %.4f\n", re[i].step, rx, re[i].xnRms);
    }
    if (recording) {
        std::printf("recorded to  %s\n", qPrintable(printable(parser.value(kRecordOption))));
    }
    return Ok;
}

} // namespace zmp::cli
