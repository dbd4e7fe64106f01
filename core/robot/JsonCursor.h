#pragma once
// Reading a JSON document strictly, one value at a time, remembering where in the document the
// value is so that every complaint names its path ("joints[3].limits_rad"). Private to the
// description loader.

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>
#include <string_view>

namespace zmp::robot {

class JsonCursor {
public:
    JsonCursor(const nlohmann::json& value, std::string path);

    const std::string& path() const { return path_; }
    [[noreturn]] void fail(const std::string& problem) const;

    /// Requires an object whose keys are all among `known` (or "comment", allowed anywhere);
    /// {"*"} allows any key.
    void expectObject(std::initializer_list<std::string_view> known) const;
    /// Requires an array of exactly `size` elements.
    void expectArray(std::size_t size) const;

    /// The member `key` of this object, which must be there.
    JsonCursor operator[](std::string_view key) const;
    /// Element `i` of this array.
    JsonCursor operator[](std::size_t i) const;

    /// A finite number in [min, max].
    double number(double min, double max) const;
    /// A finite number > 0 and ≤ max.
    double positive(double max) const;
    /// A whole number in [min, max].
    long long integer(long long min, long long max) const;
    std::string string() const;

private:
    const nlohmann::json& value_;
    std::string path_;
};

/// How a number is written in a message: the shortest form that reads back the same.
std::string formatNumber(double v);

} // namespace zmp::robot
