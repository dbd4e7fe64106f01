#pragma once

#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace zmp::control {

/// The text file beside a trained model that says what it was trained on and how: key=value
/// lines in a fixed order, '#' comments (docs/controller.md lists the keys).
class Sidecar {
public:
    static constexpr std::string_view kFormat = "zmp-svr-sidecar 1";

    /// Adds or replaces; throws InputError for a key outside [a-z0-9_.] or a value with a
    /// line break.
    void set(const std::string& key, const std::string& value);
    std::optional<std::string> get(std::string_view key) const;
    const std::vector<std::pair<std::string, std::string>>& entries() const { return entries_; }

private:
    std::vector<std::pair<std::string, std::string>> entries_;
};

/// InputError "source:line: what" for a line without '=', a bad or repeated key, or a
/// missing or unknown "format".
Sidecar readSidecar(std::istream& in, const std::string& source);
Sidecar loadSidecar(const std::filesystem::path& path);
std::string sidecarText(const Sidecar& sidecar);
void saveSidecar(const Sidecar& sidecar, const std::filesystem::path& path);

} // namespace zmp::control
