#include "control/TextInput.h"

#include "control/Errors.h"

#include <charconv>
#include <cmath>

namespace zmp::control {

LineReader::LineReader(std::istream& in, std::string source)
    : in_(in)
    , source_(std::move(source)) {}

bool LineReader::next() {
    if (!std::getline(in_, line_)) {
        return false;
    }
    ++number_;
    if (!line_.empty() && line_.back() == '\r') {
        line_.pop_back();
    }
    return true;
}

void LineReader::fail(const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(number_) + ": " + message);
}

void LineReader::failFile(const std::string& message) const {
    throw InputError(source_ + ": " + message);
}

std::string_view trim(std::string_view text) {
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) {
        return {};
    }
    const auto last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

std::vector<std::string_view> splitWhitespace(std::string_view text) {
    std::vector<std::string_view> tokens;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const auto start = text.find_first_not_of(" \t", pos);
        if (start == std::string_view::npos) {
            break;
        }
        auto end = text.find_first_of(" \t", start);
        if (end == std::string_view::npos) {
            end = text.size();
        }
        tokens.push_back(text.substr(start, end - start));
        pos = end;
    }
    return tokens;
}

std::vector<std::string_view> splitCells(std::string_view text, char separator) {
    std::vector<std::string_view> cells;
    std::size_t start = 0;
    while (true) {
        const auto end = text.find(separator, start);
        cells.push_back(
            trim(text.substr(start, end == std::string_view::npos ? end : end - start)));
        if (end == std::string_view::npos) {
            return cells;
        }
        start = end + 1;
    }
}

std::optional<double> parseFinite(std::string_view token) {
    if (token.size() > 1 && token.front() == '+') {
        token.remove_prefix(1);
    }
    double value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (token.empty() || ec != std::errc() || end != token.data() + token.size() ||
        !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

std::optional<long long> parseInteger(std::string_view token) {
    if (token.size() > 1 && token.front() == '+') {
        token.remove_prefix(1);
    }
    long long value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (token.empty() || ec != std::errc() || end != token.data() + token.size()) {
        return std::nullopt;
    }
    return value;
}

namespace {

/// The length of the valid UTF-8 sequence at the start of `text` and its code point, or 0 when
/// it does not start with one (a stray continuation byte, an overlong form, a surrogate).
std::size_t utf8Sequence(std::string_view text, char32_t* code) {
    const auto byte = [&](std::size_t i) {
        return static_cast<unsigned char>(text[i]);
    };
    const unsigned char lead = byte(0);
    std::size_t length = 0;
    char32_t value = 0;
    char32_t least = 0;
    if (lead >= 0xc2 && lead <= 0xdf) {
        length = 2, value = lead & 0x1fu, least = 0x80;
    } else if (lead >= 0xe0 && lead <= 0xef) {
        length = 3, value = lead & 0x0fu, least = 0x800;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
        length = 4, value = lead & 0x07u, least = 0x10000;
    } else {
        return 0;
    }
    if (text.size() < length) {
        return 0;
    }
    for (std::size_t i = 1; i < length; ++i) {
        if ((byte(i) & 0xc0u) != 0x80u) {
            return 0;
        }
        value = (value << 6) | (byte(i) & 0x3fu);
    }
    if (value < least || value > 0x10ffff || (value >= 0xd800 && value <= 0xdfff)) {
        return 0;
    }
    *code = value;
    return length;
}

} // namespace

std::string printable(std::string_view text, std::size_t limit) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    std::size_t shown = 0;
    std::size_t i = 0;
    for (; i < text.size() && shown < limit; ++shown) {
        const auto byte = static_cast<unsigned char>(text[i]);
        char32_t code = 0;
        if (byte >= 0x20 && byte < 0x7f) {
            out += text[i++];
        } else if (const std::size_t n = utf8Sequence(text.substr(i), &code); n > 0) {
            if (code <= 0x9f || code == 0xfffd) { // C1 controls; the replacement of a bad byte
                out += "\\u{";
                for (int shift = 12; shift >= 0; shift -= 4) {
                    out += kHex[(code >> shift) & 0xfu];
                }
                out += '}';
            } else {
                out.append(text.substr(i, n));
            }
            i += n;
        } else { // C0 controls, DEL, bytes that are not UTF-8
            out += "\\x";
            out += kHex[byte >> 4];
            out += kHex[byte & 0xf];
            ++i;
        }
    }
    if (i < text.size()) {
        out += "...";
    }
    return out;
}

std::string formatExact(double value) {
    // to_chars, unlike printf, ignores the locale (Qt applications set LC_NUMERIC from the
    // environment); general format with 17 digits is printf's "%.17g", as libsvm writes.
    char buffer[40];
    const auto result =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17);
    return std::string(buffer, result.ptr);
}

std::string formatShortest(double value) {
    char buffer[40];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

} // namespace zmp::control
