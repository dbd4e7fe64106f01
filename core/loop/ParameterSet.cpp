#include "loop/ParameterSet.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace zmp::loop {

namespace {

// Full precision for JSON (a value read back is the value written); short for messages.
std::string formatNumber(double v, int digits = 17) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    return buffer;
}

// "fixed, kurt, shifted, proposed": a choice's names, for messages.
std::string choiceList(const ParameterSpec& spec) {
    std::string list;
    for (const auto& c : spec.choices) {
        list += (list.empty() ? "" : ", ") + c;
    }
    return list;
}

} // namespace

ParameterModel::ParameterModel(std::vector<ParameterSpec> specs)
    : specs_(std::move(specs)) {
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        const auto& s = specs_[i];
        if (s.isChoice()) {
            specs_[i].min = 0;
            specs_[i].max = static_cast<double>(s.choices.size() - 1);
            specs_[i].decimals = 0;
        }
        if (!(specs_[i].min <= specs_[i].defaultValue && specs_[i].defaultValue <= specs_[i].max)) {
            throw ParameterError("parameter '" + s.name + "': default outside its range");
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (specs_[j].name == s.name) {
                throw ParameterError("parameter '" + s.name + "' is defined twice");
            }
        }
    }
}

std::optional<std::size_t> ParameterModel::find(const std::string& name) const {
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        if (specs_[i].name == name) {
            return i;
        }
    }
    return std::nullopt;
}

std::size_t ParameterModel::indexOf(const std::string& name) const {
    if (auto i = find(name)) {
        return *i;
    }
    throw ParameterError("unknown parameter '" + name + "'");
}

void ParameterModel::check(std::size_t index, double value) const {
    const auto& s = specs_.at(index);
    if (!std::isfinite(value)) {
        throw ParameterError(s.name + ": not a finite number");
    }
    if (value < s.min || value > s.max) {
        std::ostringstream message;
        message << s.name << ": " << formatNumber(value, 10) << " is out of range ["
                << formatNumber(s.min, 10) << ", " << formatNumber(s.max, 10) << "]"
                << (s.unit.empty() ? "" : " " + s.unit);
        throw ParameterError(message.str());
    }
    if (s.isChoice() && value != std::floor(value)) {
        throw ParameterError(s.name + ": a choice takes a whole index");
    }
}

ParameterSet::ParameterSet(std::shared_ptr<const ParameterModel> model, std::vector<double> values,
                           std::uint32_t version)
    : model_(std::move(model))
    , values_(std::move(values))
    , version_(version) {}

ParameterSet ParameterSet::defaults(std::shared_ptr<const ParameterModel> model) {
    std::vector<double> values;
    values.reserve(model->specs().size());
    for (const auto& s : model->specs()) {
        values.push_back(s.defaultValue);
    }
    return ParameterSet(std::move(model), std::move(values), 1);
}

ParameterSet ParameterSet::with(const std::string& name, double value) const {
    const std::size_t i = model_->indexOf(name);
    model_->check(i, value);
    std::vector<double> values = values_;
    values[i] = value;
    return ParameterSet(model_, std::move(values), version_ + 1);
}

ParameterSet ParameterSet::withChoice(const std::string& name, const std::string& choice) const {
    const std::size_t i = model_->indexOf(name);
    const auto& choices = model_->specs()[i].choices;
    const auto it = std::find(choices.begin(), choices.end(), choice);
    if (it == choices.end()) {
        throw ParameterError(name + ": '" + choice + "' is not one of " +
                             choiceList(model_->specs()[i]));
    }
    return with(name, static_cast<double>(it - choices.begin()));
}

ParameterSet ParameterSet::withValues(std::vector<double> values) const {
    if (values.size() != values_.size()) {
        throw ParameterError("a parameter set takes " + std::to_string(values_.size()) +
                             " values, not " + std::to_string(values.size()));
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
        model_->check(i, values[i]);
    }
    return ParameterSet(model_, std::move(values), version_ + 1);
}

double ParameterSet::value(const std::string& name) const {
    return values_[model_->indexOf(name)];
}

const std::string& ParameterModel::choice(std::span<const double> values,
                                          const std::string& name) const {
    const std::size_t i = indexOf(name);
    const auto& s = specs_[i];
    if (!s.isChoice()) {
        throw ParameterError(name + ": not a choice");
    }
    return s.choices.at(static_cast<std::size_t>(values[i]));
}

const std::string& ParameterSet::choice(const std::string& name) const {
    return model_->choice(values_, name);
}

std::vector<std::size_t> ParameterSet::differences(const ParameterSet& other) const {
    std::vector<std::size_t> changed;
    for (std::size_t i = 0; i < values_.size() && i < other.values_.size(); ++i) {
        if (values_[i] != other.values_[i]) {
            changed.push_back(i);
        }
    }
    return changed;
}

std::string parametersJson(const ParameterModel& model, std::span<const double> values) {
    std::string json = "{";
    const auto specs = model.specs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        json += (i ? "," : "") + std::string("\"") + specs[i].name + "\":";
        json += specs[i].isChoice()
                    ? "\"" + specs[i].choices.at(static_cast<std::size_t>(values[i])) + "\""
                    : formatNumber(values[i]);
    }
    return json + "}";
}

std::vector<double> parametersFromJson(const ParameterModel& model, std::string_view json) {
    QJsonParseError error{};
    const QJsonDocument document = QJsonDocument::fromJson(
        QByteArray(json.data(), static_cast<qsizetype>(json.size())), &error);
    if (error.error != QJsonParseError::NoError) {
        throw ParameterError("not JSON: " + error.errorString().toStdString() + " at offset " +
                             std::to_string(error.offset));
    }
    if (!document.isObject()) {
        throw ParameterError("not a JSON object of parameters");
    }
    const QJsonObject object = document.object();
    for (auto it = object.begin(); it != object.end(); ++it) {
        if (!model.find(it.key().toStdString())) {
            throw ParameterError("unknown parameter '" + it.key().toStdString() + "'");
        }
    }
    const auto specs = model.specs();
    std::vector<double> values;
    values.reserve(specs.size());
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const ParameterSpec& spec = specs[i];
        const QJsonValue v = object.value(QString::fromStdString(spec.name));
        if (v.isUndefined() && spec.absentTakesDefault) {
            values.push_back(spec.defaultValue);
            continue;
        }
        if (v.isUndefined()) {
            throw ParameterError("parameter '" + spec.name + "' is missing");
        }
        double value = 0;
        if (spec.isChoice()) {
            const auto it =
                std::find(spec.choices.begin(), spec.choices.end(), v.toString().toStdString());
            if (!v.isString() || it == spec.choices.end()) {
                throw ParameterError(spec.name + ": takes one of " + choiceList(spec));
            }
            value = static_cast<double>(it - spec.choices.begin());
        } else if (v.isDouble()) {
            value = v.toDouble();
        } else {
            throw ParameterError(spec.name + ": not a number");
        }
        model.check(i, value);
        values.push_back(value);
    }
    return values;
}

std::string ParameterSet::toJson() const {
    return parametersJson(*model_, values_);
}

} // namespace zmp::loop
