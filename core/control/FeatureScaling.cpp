#include "control/FeatureScaling.h"

#include "control/Errors.h"
#include "control/TextFile.h"
#include "control/TextInput.h"

#include <cmath>

namespace zmp::control {

namespace {

constexpr int kMaxScaledFeatures = 4096;

} // namespace

FeatureScaling::FeatureScaling(double lower, double upper, std::vector<Range> ranges,
                               std::optional<TargetRange> target)
    : lower_(lower)
    , upper_(upper)
    , ranges_(std::move(ranges))
    , target_(target) {
    if (!(lower_ < upper_) || !std::isfinite(lower_) || !std::isfinite(upper_)) {
        throw InputError("scaling: lower " + formatExact(lower_) + " must be below upper " +
                         formatExact(upper_));
    }
    if (target_ && (!(target_->lower < target_->upper) || !(target_->min <= target_->max))) {
        throw InputError("scaling: the target's range is inconsistent");
    }
    int previous = 0;
    for (const Range& r : ranges_) {
        if (r.index <= previous || r.index > kMaxScaledFeatures) {
            throw InputError("scaling: feature index " + std::to_string(r.index) +
                             " out of order or out of range");
        }
        if (!(r.min <= r.max) || !std::isfinite(r.min) || !std::isfinite(r.max)) {
            throw InputError("scaling: feature " + std::to_string(r.index) + " has min " +
                             formatExact(r.min) + " above max " + formatExact(r.max));
        }
        previous = r.index;
    }
    const std::size_t width = ranges_.empty() ? 0 : static_cast<std::size_t>(ranges_.back().index);
    min_.assign(width, 0.0);
    max_.assign(width, 0.0);
    used_.assign(width, false);
    for (const Range& r : ranges_) {
        const auto j = static_cast<std::size_t>(r.index - 1);
        min_[j] = r.min;
        max_[j] = r.max;
        used_[j] = r.min != r.max;
    }
}

FeatureScaling FeatureScaling::fit(const Eigen::MatrixXd& features, double lower, double upper) {
    std::vector<Range> ranges;
    for (Eigen::Index j = 0; j < features.cols(); ++j) {
        const double lo = features.rows() == 0 ? 0.0 : features.col(j).minCoeff();
        const double hi = features.rows() == 0 ? 0.0 : features.col(j).maxCoeff();
        // svm-scale leaves single-valued features out of its file; so does this.
        if (lo != hi) {
            ranges.push_back({static_cast<int>(j + 1), lo, hi});
        }
    }
    return FeatureScaling(lower, upper, std::move(ranges));
}

double FeatureScaling::scale(std::size_t feature, double value) const {
    if (feature >= used_.size() || !used_[feature]) {
        return 0.0;
    }
    // svm-scale's output(): the end points map exactly, the rest linearly.
    if (value == min_[feature]) {
        return lower_;
    }
    if (value == max_[feature]) {
        return upper_;
    }
    return lower_ + (upper_ - lower_) * (value - min_[feature]) / (max_[feature] - min_[feature]);
}

void FeatureScaling::apply(std::span<const double> raw, std::span<double> scaled) const {
    for (std::size_t j = 0; j < raw.size() && j < scaled.size(); ++j) {
        scaled[j] = scale(j, raw[j]);
    }
}

Eigen::MatrixXd FeatureScaling::apply(const Eigen::MatrixXd& features) const {
    Eigen::MatrixXd scaled(features.rows(), features.cols());
    for (Eigen::Index j = 0; j < features.cols(); ++j) {
        for (Eigen::Index i = 0; i < features.rows(); ++i) {
            scaled(i, j) = scale(static_cast<std::size_t>(j), features(i, j));
        }
    }
    return scaled;
}

double FeatureScaling::unscaleTarget(double scaled) const {
    if (!target_) {
        return scaled;
    }
    const TargetRange& t = *target_;
    return t.min + (scaled - t.lower) * (t.max - t.min) / (t.upper - t.lower);
}

namespace {

class ScalingParser {
public:
    ScalingParser(std::istream& in, const std::string& source)
        : reader_(in, source) {}

    FeatureScaling parse() {
        std::optional<FeatureScaling::TargetRange> target;
        std::string_view first = nextLine("the 'x' or 'y' line");
        if (first == "y") {
            const auto bounds = pair("y_lower y_upper");
            if (!(bounds.first < bounds.second)) {
                reader_.fail("y_lower must be below y_upper");
            }
            const auto range = pair("y_min y_max");
            if (!(range.first <= range.second)) {
                reader_.fail("y_min must not exceed y_max");
            }
            target =
                FeatureScaling::TargetRange{bounds.first, bounds.second, range.first, range.second};
            first = nextLine("the 'x' line");
        }
        if (first != "x") {
            reader_.fail("expected 'x' (or 'y'), got '" + printable(first) + "'");
        }
        const auto bounds = pair("lower upper");
        if (!(bounds.first < bounds.second)) {
            reader_.fail("lower must be below upper");
        }
        std::vector<FeatureScaling::Range> ranges;
        while (reader_.next()) {
            const auto tokens = splitWhitespace(reader_.line());
            if (tokens.empty()) {
                continue;
            }
            if (tokens.size() != 3) {
                reader_.fail("expected 'index min max', got " + std::to_string(tokens.size()) +
                             " fields");
            }
            const auto index = parseInteger(tokens[0]);
            if (!index || *index < 1 || *index > kMaxScaledFeatures) {
                reader_.fail("feature index '" + printable(tokens[0]) +
                             "' is not a whole number in [1, " +
                             std::to_string(kMaxScaledFeatures) + "]");
            }
            if (!ranges.empty() && *index <= ranges.back().index) {
                reader_.fail("feature index " + std::to_string(*index) + " after " +
                             std::to_string(ranges.back().index) + " (indices must increase)");
            }
            const double lo = numberAt(tokens[1], "min");
            const double hi = numberAt(tokens[2], "max");
            if (!(lo <= hi)) {
                reader_.fail("feature " + std::to_string(*index) + ": min above max");
            }
            ranges.push_back({static_cast<int>(*index), lo, hi});
        }
        return FeatureScaling(bounds.first, bounds.second, std::move(ranges), target);
    }

private:
    std::string_view nextLine(const std::string& expected) {
        while (reader_.next()) {
            const std::string_view line = trim(reader_.line());
            if (!line.empty()) {
                return line;
            }
        }
        reader_.failFile("truncated: " + expected + " is missing");
    }

    std::pair<double, double> pair(const std::string& names) {
        const auto tokens = splitWhitespace(nextLine("the '" + names + "' line"));
        if (tokens.size() != 2) {
            reader_.fail("expected '" + names + "', got " + std::to_string(tokens.size()) +
                         " fields");
        }
        return {numberAt(tokens[0], names), numberAt(tokens[1], names)};
    }

    double numberAt(std::string_view token, const std::string& what) {
        const auto value = parseFinite(token);
        if (!value) {
            reader_.fail(what + ": '" + printable(token) + "' is not a finite number");
        }
        return *value;
    }

    LineReader reader_;
};

} // namespace

FeatureScaling readFeatureScaling(std::istream& in, const std::string& source) {
    return ScalingParser(in, source).parse();
}

FeatureScaling loadFeatureScaling(const std::filesystem::path& path) {
    return withInputFile(path,
                         [&](std::istream& in) { return readFeatureScaling(in, path.string()); });
}

std::string featureScalingText(const FeatureScaling& scaling) {
    std::string text;
    if (const auto& t = scaling.target()) {
        text += "y\n" + formatExact(t->lower) + " " + formatExact(t->upper) + "\n" +
                formatExact(t->min) + " " + formatExact(t->max) + "\n";
    }
    text += "x\n" + formatExact(scaling.lower()) + " " + formatExact(scaling.upper()) + "\n";
    for (const auto& r : scaling.ranges()) {
        if (r.min != r.max) {
            text += std::to_string(r.index) + " " + formatExact(r.min) + " " + formatExact(r.max) +
                    "\n";
        }
    }
    return text;
}

void saveFeatureScaling(const FeatureScaling& scaling, const std::filesystem::path& path) {
    writeTextFile(path, featureScalingText(scaling));
}

} // namespace zmp::control
