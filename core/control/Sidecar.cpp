#include "control/Sidecar.h"

#include "control/Errors.h"
#include "control/TextFile.h"
#include "control/TextInput.h"

#include <algorithm>

namespace zmp::control {

namespace {

bool validKey(std::string_view key) {
    return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
    });
}

} // namespace

void Sidecar::set(const std::string& key, const std::string& value) {
    if (!validKey(key)) {
        throw InputError("sidecar: bad key '" + key + "'");
    }
    if (value.find_first_of("\r\n") != std::string::npos) {
        throw InputError("sidecar: the value of '" + key + "' has a line break");
    }
    for (auto& entry : entries_) {
        if (entry.first == key) {
            entry.second = value;
            return;
        }
    }
    entries_.emplace_back(key, value);
}

std::optional<std::string> Sidecar::get(std::string_view key) const {
    for (const auto& [k, v] : entries_) {
        if (k == key) {
            return v;
        }
    }
    return std::nullopt;
}

Sidecar readSidecar(std::istream& in, const std::string& source) {
    LineReader reader(in, source);
    Sidecar sidecar;
    while (reader.next()) {
        const std::string_view line = trim(reader.line());
        if (line.empty() || line.front() == '#') {
            continue;
        }
        const auto equals = line.find('=');
        if (equals == std::string_view::npos) {
            reader.fail("expected key=value");
        }
        const std::string key(trim(line.substr(0, equals)));
        if (!validKey(key)) {
            reader.fail("bad key '" + printable(key) + "'");
        }
        if (sidecar.get(key)) {
            reader.fail("'" + key + "' given twice");
        }
        sidecar.set(key, std::string(trim(line.substr(equals + 1))));
    }
    const auto format = sidecar.get("format");
    if (!format) {
        reader.failFile("no 'format' line: not a model sidecar");
    }
    if (*format != Sidecar::kFormat) {
        reader.failFile("unknown format '" + printable(*format) + "' (this program reads '" +
                        std::string(Sidecar::kFormat) + "')");
    }
    return sidecar;
}

Sidecar loadSidecar(const std::filesystem::path& path) {
    return withInputFile(path, [&](std::istream& in) { return readSidecar(in, path.string()); });
}

std::string sidecarText(const Sidecar& sidecar) {
    std::string text = "# What this SVR model was trained on and how (docs/controller.md).\n";
    for (const auto& [key, value] : sidecar.entries()) {
        text += key + "=" + value + "\n";
    }
    return text;
}

void saveSidecar(const Sidecar& sidecar, const std::filesystem::path& path) {
    writeTextFile(path, sidecarText(sidecar));
}

} // namespace zmp::control
