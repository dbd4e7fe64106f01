#include "robot/JsonCursor.h"

#include "robot/DescriptionError.h"

#include "control/TextInput.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace zmp::robot {

namespace {

std::string describe(const nlohmann::json& v) {
    switch (v.type()) {
    case nlohmann::json::value_t::null:
        return "null";
    case nlohmann::json::value_t::object:
        return "an object";
    case nlohmann::json::value_t::array:
        return "an array";
    case nlohmann::json::value_t::string:
        return "the string " + v.dump();
    case nlohmann::json::value_t::boolean:
        return v.get<bool>() ? "true" : "false";
    default:
        return v.dump();
    }
}

} // namespace

std::string formatNumber(double v) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return {buffer, result.ptr};
}

JsonCursor::JsonCursor(const nlohmann::json& value, std::string path)
    : value_(value)
    , path_(std::move(path)) {}

void JsonCursor::fail(const std::string& problem) const {
    throw DescriptionError(path_, problem);
}

void JsonCursor::expectObject(std::initializer_list<std::string_view> known) const {
    if (!value_.is_object()) {
        fail("expected an object, got " + describe(value_));
    }
    for (const auto& [key, member] : value_.items()) {
        if (key == "comment" || (known.size() == 1 && *known.begin() == "*")) {
            continue;
        }
        if (std::find(known.begin(), known.end(), key) == known.end()) {
            fail("unknown key '" + control::printable(key) + "'"); // the file's bytes, escaped
        }
    }
}

void JsonCursor::expectArray(std::size_t size) const {
    if (!value_.is_array()) {
        fail("expected an array, got " + describe(value_));
    }
    if (value_.size() != size) {
        fail("expected " + std::to_string(size) + " elements, got " +
             std::to_string(value_.size()));
    }
}

JsonCursor JsonCursor::operator[](std::string_view key) const {
    const auto it = value_.find(key);
    if (it == value_.end()) {
        fail("missing key '" + std::string(key) + "'");
    }
    return {*it, path_.empty() ? std::string(key) : path_ + "." + std::string(key)};
}

JsonCursor JsonCursor::operator[](std::size_t i) const {
    return {value_.at(i), path_ + "[" + std::to_string(i) + "]"};
}

double JsonCursor::number(double min, double max) const {
    if (!value_.is_number()) {
        fail("expected a number, got " + describe(value_));
    }
    const double v = value_.get<double>();
    if (!std::isfinite(v) || v < min || v > max) {
        fail(formatNumber(v) + " is out of range [" + formatNumber(min) + ", " + formatNumber(max) +
             "]");
    }
    return v;
}

double JsonCursor::positive(double max) const {
    const double v = number(0.0, max);
    if (v == 0.0) {
        fail("must be greater than 0");
    }
    return v;
}

long long JsonCursor::integer(long long min, long long max) const {
    if (!value_.is_number_integer()) {
        fail("expected a whole number, got " + describe(value_));
    }
    const long long v = value_.get<long long>();
    if (v < min || v > max) {
        fail(std::to_string(v) + " is out of range [" + std::to_string(min) + ", " +
             std::to_string(max) + "]");
    }
    return v;
}

std::string JsonCursor::string() const {
    if (!value_.is_string()) {
        fail("expected a string, got " + describe(value_));
    }
    return value_.get<std::string>();
}

} // namespace zmp::robot
