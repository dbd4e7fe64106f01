#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <istream>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace zmp::control {

/// The linear scaling of svm-scale: each feature from its [min, max] to [lower, upper], and
/// optionally the target from [yMin, yMax] to [yLower, yUpper]. Same rules as svm-scale, so a
/// file written by `svm-scale -s` applies here unchanged:
/// - a feature whose min equals its max, or that the file does not list, scales to 0;
/// - a value equal to min (max) gives lower (upper) exactly; values outside [min, max]
///   extrapolate linearly (no clamping).
class FeatureScaling {
public:
    struct Range {
        int index; ///< libsvm's feature index, from 1
        double min;
        double max;
    };
    struct TargetRange {
        double lower;
        double upper;
        double min;
        double max;
    };

    /// Throws InputError when lower >= upper, a range has min > max, or indices do not increase.
    FeatureScaling(double lower, double upper, std::vector<Range> ranges,
                   std::optional<TargetRange> target = std::nullopt);

    /// The ranges of each column of `features` (rows are samples; column j is index j + 1),
    /// scaled to [lower, upper]: what svm-scale -l lower -u upper -s computes.
    static FeatureScaling fit(const Eigen::MatrixXd& features, double lower = -1.0,
                              double upper = 1.0);

    /// scaled[j] for raw[j]; scaled.size() must equal raw.size().
    void apply(std::span<const double> raw, std::span<double> scaled) const;
    /// Every row of `features` scaled.
    Eigen::MatrixXd apply(const Eigen::MatrixXd& features) const;
    /// A prediction back in the target's own units (the identity without target scaling).
    double unscaleTarget(double scaled) const;

    double lower() const { return lower_; }
    double upper() const { return upper_; }
    const std::vector<Range>& ranges() const { return ranges_; }
    const std::optional<TargetRange>& target() const { return target_; }

private:
    double scale(std::size_t feature, double value) const;

    double lower_;
    double upper_;
    std::vector<Range> ranges_;
    std::optional<TargetRange> target_;
    // By feature position (index - 1): min, max and whether the feature is scaled at all.
    std::vector<double> min_;
    std::vector<double> max_;
    std::vector<bool> used_;
};

/// Reads the file `svm-scale -s` writes ("y" block optional, "x" block, "index min max"
/// lines); InputError "source:line: what" when malformed.
FeatureScaling readFeatureScaling(std::istream& in, const std::string& source);
FeatureScaling loadFeatureScaling(const std::filesystem::path& path);

/// The file as svm-scale -s writes it (byte for byte for the same ranges).
std::string featureScalingText(const FeatureScaling& scaling);
void saveFeatureScaling(const FeatureScaling& scaling, const std::filesystem::path& path);

} // namespace zmp::control
