#include "control/SvrModelReader.h"

#include "control/Errors.h"
#include "control/TextFile.h"
#include "control/TextInput.h"

#include <algorithm>
#include <map>
#include <optional>
#include <vector>

namespace zmp::control {

namespace {

// One support vector as read: its coefficient and its sparse (index, value) pairs.
struct SparseRow {
    double coefficient;
    std::vector<std::pair<long long, double>> entries;
};

// The header lines libsvm writes before "SV", with the line each was found on.
struct Header {
    std::map<std::string, std::pair<std::vector<std::string>, int>, std::less<>> values;
};

const std::vector<std::string>* find(const Header& header, std::string_view key) {
    const auto it = header.values.find(key);
    return it == header.values.end() ? nullptr : &it->second.first;
}

class ModelParser {
public:
    ModelParser(std::istream& in, const std::string& source, const SvrModelLimits& limits)
        : reader_(in, source)
        , limits_(limits) {}

    SvrModel parse() {
        readHeader();
        const SvmType type = svmType();
        const Kernel kernel = readKernel();
        requireSingle("nr_class", "2");
        const long long total = totalSupportVectors();
        const double rho = number("rho", "rho");
        std::optional<double> probA;
        if (find(header_, "probA") != nullptr) {
            probA = number("probA", "probA");
        }
        for (const char* key : {"label", "nr_sv", "probB"}) {
            if (find(header_, key) != nullptr) {
                failAt(key, std::string("'") + key +
                                "' belongs to a classifier, not to a regression model");
            }
        }
        std::vector<SparseRow> rows = readSupportVectors(total);
        return SvrModel(type, kernel, dense(rows), coefficients(rows), rho, probA);
    }

private:
    void readHeader() {
        static const std::vector<std::string_view> known{
            "svm_type", "kernel_type", "degree", "gamma", "coef0", "nr_class",
            "total_sv", "rho",         "label",  "probA", "probB", "nr_sv"};
        while (reader_.next()) {
            const auto tokens = splitWhitespace(reader_.line());
            if (tokens.empty()) {
                reader_.fail("empty line in the model's header");
            }
            if (tokens.front() == "SV") {
                if (tokens.size() != 1) {
                    reader_.fail("unexpected text after 'SV'");
                }
                svLine_ = reader_.number();
                return;
            }
            const std::string key(tokens.front());
            if (std::find(known.begin(), known.end(), key) == known.end()) {
                reader_.fail("unknown header line '" + printable(key) + "'");
            }
            if (tokens.size() < 2) {
                reader_.fail("'" + key + "' has no value");
            }
            if (header_.values.contains(key)) {
                reader_.fail("'" + key + "' given twice");
            }
            header_.values[key] = {std::vector<std::string>(tokens.begin() + 1, tokens.end()),
                                   reader_.number()};
        }
        if (reader_.number() == 0) {
            reader_.failFile("empty file: not an SVR model");
        }
        reader_.failFile("truncated: the header ends at line " + std::to_string(reader_.number()) +
                         " without the 'SV' line");
    }

    [[noreturn]] void failAt(std::string_view key, const std::string& message) const {
        const auto it = header_.values.find(key);
        const int line = it == header_.values.end() ? svLine_ : it->second.second;
        throw InputError(reader_.source() + ":" + std::to_string(line) + ": " + message);
    }

    const std::string& single(std::string_view key) {
        const auto* values = find(header_, key);
        if (values == nullptr) {
            reader_.failFile("missing header line '" + std::string(key) + "'");
        }
        if (values->size() != 1) {
            failAt(key, "'" + std::string(key) + "' takes one value, got " +
                            std::to_string(values->size()));
        }
        return values->front();
    }

    void requireSingle(std::string_view key, std::string_view expected) {
        if (single(key) != expected) {
            failAt(key, "'" + std::string(key) + " " + printable(single(key)) +
                            "': a regression model has " + std::string(key) + " " +
                            std::string(expected));
        }
    }

    double number(std::string_view key, const std::string& what) {
        const auto value = parseFinite(single(key));
        if (!value) {
            failAt(key, what + ": '" + printable(single(key)) + "' is not a finite number");
        }
        return *value;
    }

    SvmType svmType() {
        const std::string& name = single("svm_type");
        if (const auto type = svmTypeFromString(name)) {
            return *type;
        }
        if (name == "c_svc" || name == "nu_svc" || name == "one_class") {
            failAt("svm_type", "svm_type '" + printable(name) +
                                   "' is not a regression model (train with svm-train -s 3 "
                                   "or -s 4)");
        }
        failAt("svm_type", "unknown svm_type '" + printable(name) + "'");
    }

    Kernel readKernel() {
        const std::string& name = single("kernel_type");
        const auto type = kernelTypeFromString(name);
        if (!type) {
            failAt("kernel_type", name == "precomputed"
                                      ? std::string("precomputed kernels are not supported")
                                      : "unknown kernel_type '" + printable(name) + "'");
        }
        Kernel kernel;
        kernel.type = *type;
        kernel.degree = 0;
        kernel.gamma = 0.0;
        kernel.coef0 = 0.0;
        const bool usesGamma = *type != KernelType::Linear;
        const bool usesCoef0 = *type == KernelType::Polynomial || *type == KernelType::Sigmoid;
        // libsvm writes exactly the parameters its kernel uses; when one it needs is missing
        // its loader leaves it uninitialised, so here a missing one is an error.
        if (*type == KernelType::Polynomial || find(header_, "degree") != nullptr) {
            const auto degree = parseInteger(single("degree"));
            if (!degree || *degree < 0 || *degree > 1'000'000) {
                failAt("degree", "degree: '" + printable(single("degree")) +
                                     "' is not a whole number in [0, 1000000]");
            }
            kernel.degree = static_cast<int>(*degree);
        }
        if (usesGamma || find(header_, "gamma") != nullptr) {
            kernel.gamma = number("gamma", "gamma");
        }
        if (usesCoef0 || find(header_, "coef0") != nullptr) {
            kernel.coef0 = number("coef0", "coef0");
        }
        return kernel;
    }

    long long totalSupportVectors() {
        const auto total = parseInteger(single("total_sv"));
        if (!total || *total < 0) {
            failAt("total_sv",
                   "total_sv: '" + printable(single("total_sv")) + "' is not a whole number >= 0");
        }
        if (*total > limits_.maxSupportVectors) {
            failAt("total_sv", "total_sv " + printable(single("total_sv")) + " is absurd (limit " +
                                   std::to_string(limits_.maxSupportVectors) + ")");
        }
        return *total;
    }

    std::vector<SparseRow> readSupportVectors(long long total) {
        std::vector<SparseRow> rows;
        // Grows with the lines actually read, never reserved from total_sv: a truncated file
        // claiming millions of vectors costs nothing.
        while (reader_.next()) {
            const auto tokens = splitWhitespace(reader_.line());
            if (tokens.empty()) {
                // Blank lines are allowed at the end only.
                blankLine_ = blankLine_ == 0 ? reader_.number() : blankLine_;
                continue;
            }
            if (static_cast<long long>(rows.size()) == total) {
                reader_.fail("more support vectors than total_sv " + std::to_string(total) +
                             " (line " + std::to_string(totalLine()) + ")");
            }
            if (blankLine_ != 0) {
                reader_.fail("blank line among the support vectors (line " +
                             std::to_string(blankLine_) + ")");
            }
            rows.push_back(parseRow(tokens, static_cast<long long>(rows.size()) + 1));
            widest_ = std::max(
                widest_, rows.back().entries.empty() ? 0LL : rows.back().entries.back().first);
            if (widest_ > 0 &&
                static_cast<long long>(rows.size()) > limits_.maxDenseValues / widest_) {
                reader_.fail("the model is absurdly large: " + std::to_string(rows.size()) +
                             " support vectors of " + std::to_string(widest_) + " features");
            }
        }
        if (static_cast<long long>(rows.size()) < total) {
            reader_.failFile("truncated: " + std::to_string(rows.size()) + " of " +
                             std::to_string(total) + " support vectors (total_sv at line " +
                             std::to_string(totalLine()) + ")");
        }
        return rows;
    }

    int totalLine() const { return header_.values.at("total_sv").second; }

    SparseRow parseRow(const std::vector<std::string_view>& tokens, long long ordinal) {
        const std::string which = "support vector " + std::to_string(ordinal);
        SparseRow row{};
        const auto coefficient = parseFinite(tokens.front());
        if (!coefficient) {
            reader_.fail(which + ": coefficient '" + printable(tokens.front()) +
                         "' is not a finite number");
        }
        row.coefficient = *coefficient;
        long long previous = 0;
        for (std::size_t t = 1; t < tokens.size(); ++t) {
            const std::string_view token = tokens[t];
            const auto colon = token.find(':');
            if (colon == std::string_view::npos) {
                reader_.fail(which + ": '" + printable(token) +
                             "' is not index:value (one coefficient per vector in a "
                             "regression model)");
            }
            const auto index = parseInteger(token.substr(0, colon));
            const auto value = parseFinite(token.substr(colon + 1));
            if (!index || *index < 1) {
                reader_.fail(which + ": index in '" + printable(token) +
                             "' is not a whole number >= 1");
            }
            if (*index > limits_.maxFeatureIndex) {
                reader_.fail(which + ": feature index " + std::to_string(*index) +
                             " is absurd (limit " + std::to_string(limits_.maxFeatureIndex) + ")");
            }
            if (*index <= previous) {
                reader_.fail(which + ": feature index " + std::to_string(*index) + " after " +
                             std::to_string(previous) + " (indices must increase)");
            }
            if (!value) {
                reader_.fail(which + ": value in '" + printable(token) +
                             "' is not a finite number");
            }
            row.entries.emplace_back(*index, *value);
            previous = *index;
        }
        return row;
    }

    Eigen::MatrixXd dense(const std::vector<SparseRow>& rows) const {
        Eigen::MatrixXd vectors = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()),
                                                        static_cast<Eigen::Index>(widest_));
        for (std::size_t i = 0; i < rows.size(); ++i) {
            for (const auto& [index, value] : rows[i].entries) {
                vectors(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(index - 1)) = value;
            }
        }
        return vectors;
    }

    static Eigen::VectorXd coefficients(const std::vector<SparseRow>& rows) {
        Eigen::VectorXd c(static_cast<Eigen::Index>(rows.size()));
        for (std::size_t i = 0; i < rows.size(); ++i) {
            c(static_cast<Eigen::Index>(i)) = rows[i].coefficient;
        }
        return c;
    }

    LineReader reader_;
    SvrModelLimits limits_;
    Header header_;
    int svLine_ = 0;
    long long widest_ = 0;
    int blankLine_ = 0; ///< the first blank line after the "SV" line, 0 if none
};

} // namespace

SvrModel readSvrModel(std::istream& in, const std::string& source, const SvrModelLimits& limits) {
    return ModelParser(in, source, limits).parse();
}

SvrModel loadSvrModel(const std::filesystem::path& path, const SvrModelLimits& limits) {
    return withInputFile(path,
                         [&](std::istream& in) { return readSvrModel(in, path.string(), limits); });
}

} // namespace zmp::control
