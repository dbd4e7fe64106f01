#pragma once

#include <string>

namespace zmp::session {

/// `path` with every byte but the unreserved ones (RFC 3986: letters, digits, - _ . ~) and '/'
/// percent-encoded (%XX, upper-case hex): what a file: URI (sqlite.org/uri.html) and a trash
/// information file's Path key (freedesktop.org Trash specification) hold, so that a name with
/// '?', '#', '%', a space or a newline still names the file.
std::string percentEncodedPath(const std::string& path);

} // namespace zmp::session
