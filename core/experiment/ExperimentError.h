#pragma once

#include <stdexcept>

namespace zmp::experiment {

/// What an experiment refuses before it walks (a bad grid, a swing time out of range): the
/// message names the option or value. zmpctl: exit 2.
class ExperimentUsageError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// A file or folder the experiment cannot make, or a session that exists already (never
/// written over). zmpctl: exit 5.
class ExperimentIoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace zmp::experiment
