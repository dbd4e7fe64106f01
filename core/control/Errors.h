#pragma once

#include <stdexcept>

namespace zmp::control {

/// Bad input: a malformed or inconsistent model, scaling, sidecar or CSV file, or a parameter
/// out of its range. The message names what is wrong and, for files, "source:line:".
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A file could not be opened, read or written.
class FileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Training was cancelled through its cancellation flag.
class TrainingCancelled : public std::runtime_error {
public:
    TrainingCancelled()
        : std::runtime_error("training cancelled") {}
};

} // namespace zmp::control
