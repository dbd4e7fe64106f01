#pragma once

#include <stdexcept>

namespace zmp::estimation {

/// Thrown when data cannot give an estimate: too few samples, non-finite values, unordered
/// times. The message says what is wrong.
class EstimationError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

} // namespace zmp::estimation
