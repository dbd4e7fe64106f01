#include "session/SessionTrash.h"

#include "session/PercentEncoding.h"
#include "session/SessionError.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace zmp::session {

namespace {

namespace fs = std::filesystem;

// The trash specification's folders are the user's alone.
constexpr mode_t kTrashMode = 0700;
// How many names one file may try in a trash that holds many of the same name.
constexpr int kMaxNames = 10000;

std::string reason(int error) {
    return std::strerror(error);
}

bool isAbsolute(const std::string& p) {
    return !p.empty() && p.front() == '/';
}

bool isDirectory(const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string absoluteOf(const std::string& file) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(file, ec);
    return (ec ? fs::path(file) : absolute).lexically_normal().string();
}

// The folder itself, else the nearest folder above it that exists: where it would be made.
std::string nearestExisting(fs::path p) {
    struct stat st {};
    while (::stat(p.c_str(), &st) != 0 && p.has_parent_path() && p.parent_path() != p) {
        p = p.parent_path();
    }
    return p.string();
}

// The top folder of the file system `folder` is on: its mount point (the trash
// specification's $topdir), found by going up while the device stays the same.
std::string topdirOf(const std::string& folder) {
    std::error_code ec;
    fs::path p = fs::canonical(folder, ec);
    if (ec) {
        p = folder;
    }
    struct stat here {};
    if (::stat(p.c_str(), &here) != 0) {
        return p.string();
    }
    while (p.has_parent_path() && p.parent_path() != p) {
        struct stat up {};
        if (::stat(p.parent_path().c_str(), &up) != 0 || up.st_dev != here.st_dev) {
            break;
        }
        p = p.parent_path();
    }
    return p.string();
}

// Makes `folder` and the folders above it that are missing (each 0700), from the nearest one
// that exists down.
void makeFolders(const fs::path& folder) {
    if (isDirectory(folder.string())) {
        return;
    }
    if (folder.has_parent_path() && folder.parent_path() != folder) {
        makeFolders(folder.parent_path());
    }
    if (::mkdir(folder.c_str(), kTrashMode) != 0 && !(errno == EEXIST && isDirectory(folder))) {
        throw SessionError(SessionError::Kind::Io,
                           folder.string() + ": the trash cannot be made: " + reason(errno));
    }
}

// The spec's DeletionDate: local time, YYYY-MM-DDThh:mm:ss.
std::string localNow() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char text[32];
    const std::size_t n = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &local);
    return std::string(text, n);
}

bool writeAll(int fd, const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            return false;
        }
        done += static_cast<std::size_t>(n);
    }
    return true;
}

// rename() that never replaces `to` (0, or -1 with errno): renameat2's RENAME_NOREPLACE, else a
// hard link and unlink (file systems without renameat2), else a rename after a check.
int renameNoReplace(const std::string& from, const std::string& to) {
#ifdef RENAME_NOREPLACE
    if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) {
        return 0;
    }
    if (errno != EINVAL && errno != ENOSYS) {
        return -1;
    }
#endif
    if (::link(from.c_str(), to.c_str()) == 0) {
        if (::unlink(from.c_str()) == 0) {
            return 0;
        }
        const int e = errno;
        ::unlink(to.c_str());
        errno = e;
        return -1;
    }
    if (errno != EPERM && errno != ENOTSUP) {
        return -1; // EEXIST, EXDEV, EACCES...: as they are
    }
    struct stat st {};
    if (::lstat(to.c_str(), &st) == 0) {
        errno = EEXIST;
        return -1;
    }
    return std::rename(from.c_str(), to.c_str());
}

// One file in the trash: where it was, where it is, its information file.
struct Trashed {
    std::string from;
    std::string to;
    std::string info;
};

Trashed moveOne(const std::string& file, const TrashFolder& trash) {
    const std::string from = absoluteOf(file);
    const std::string name = fs::path(from).filename().string();
    const std::string content =
        "[Trash Info]\nPath=" + percentEncodedPath(from) + "\nDeletionDate=" + localNow() + "\n";
    for (int k = 0; k < kMaxNames; ++k) {
        const std::string trashed = k == 0 ? name : name + "." + std::to_string(k + 1);
        const std::string info = trash.path + "/info/" + trashed + ".trashinfo";
        // The information file first, made exclusively: the name is this move's alone.
        const int fd = ::open(info.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        if (fd < 0) {
            if (errno == EEXIST) {
                continue;
            }
            throw SessionError(SessionError::Kind::Io, info + ": cannot be made: " + reason(errno));
        }
        const bool written = writeAll(fd, content);
        const int writeError = errno;
        if (::close(fd) != 0 || !written) {
            const int e = written ? errno : writeError;
            ::unlink(info.c_str());
            throw SessionError(SessionError::Kind::Io, info + ": cannot be written: " + reason(e));
        }
        const std::string to = trash.path + "/files/" + trashed;
        if (renameNoReplace(from, to) == 0) {
            return {from, to, info};
        }
        const int e = errno;
        ::unlink(info.c_str());
        if (e != EEXIST) {
            throw SessionError(SessionError::Kind::Io, from + ": cannot be moved into the trash " +
                                                           trash.path + ": " + reason(e));
        }
    }
    throw SessionError(SessionError::Kind::Io,
                       from + ": the trash " + trash.path + " holds too many files of its name");
}

} // namespace

SessionTrash::Environment SessionTrash::Environment::fromProcess() {
    Environment e;
    const char* home = std::getenv("HOME");
    const char* data = std::getenv("XDG_DATA_HOME");
    e.home = home ? home : "";
    e.dataHome = data ? data : "";
    e.uid = static_cast<unsigned>(::getuid());
    return e;
}

SessionTrash::SessionTrash(Environment environment)
    : environment_(std::move(environment)) {}

std::optional<std::string> SessionTrash::homeTrash(std::string* why) const {
    const Environment& e = environment_;
    // XDG base directories: a relative path is invalid and ignored.
    if (isAbsolute(e.dataHome)) {
        if (!isDirectory(e.dataHome)) {
            *why = "XDG_DATA_HOME (" + e.dataHome + ") is not a folder";
            return std::nullopt;
        }
        return (fs::path(e.dataHome) / "Trash").lexically_normal().string();
    }
    if (e.home.empty()) {
        *why = "HOME is not set";
        return std::nullopt;
    }
    if (!isAbsolute(e.home) || !isDirectory(e.home)) {
        *why = "HOME (" + e.home + ") is not an absolute path to a folder";
        return std::nullopt;
    }
    return (fs::path(e.home) / ".local/share/Trash").lexically_normal().string();
}

std::optional<std::string> SessionTrash::topdirTrash(const std::string& topdir,
                                                     std::string* why) const {
    const std::string uid = std::to_string(environment_.uid);
    const auto ownFolder = [this](const std::string& p) {
        struct stat st {};
        return ::lstat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode) &&
               st.st_uid == environment_.uid && ::access(p.c_str(), W_OK | X_OK) == 0;
    };
    // Method 1: an administrator's $topdir/.Trash (a folder, not a link, sticky).
    const std::string shared = (fs::path(topdir) / ".Trash").string();
    struct stat st {};
    if (::lstat(shared.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && (st.st_mode & S_ISVTX) != 0) {
        const std::string mine = shared + "/" + uid;
        struct stat m {};
        if (::lstat(mine.c_str(), &m) == 0
                ? ownFolder(mine)
                : errno == ENOENT && ::access(shared.c_str(), W_OK) == 0) {
            return mine;
        }
    }
    // Method 2: $topdir/.Trash-$uid.
    const std::string own = (fs::path(topdir) / (".Trash-" + uid)).string();
    struct stat o {};
    if (::lstat(own.c_str(), &o) == 0) {
        if (ownFolder(own)) {
            return own;
        }
        *why = own + " is not this user's own folder";
        return std::nullopt;
    }
    if (errno == ENOENT && ::access(topdir.c_str(), W_OK | X_OK) == 0) {
        return own;
    }
    *why = "its trash " + own + " cannot be made: " + reason(errno);
    return std::nullopt;
}

std::optional<TrashFolder> SessionTrash::folderFor(const std::string& file,
                                                   std::string* why) const {
    std::string whyNot;
    const auto refuse = [&](const std::string& text) {
        if (why) {
            *why = text;
        }
        return std::nullopt;
    };
    const std::string folder = fs::path(absoluteOf(file)).parent_path().string();
    struct stat here {};
    if (::stat(folder.c_str(), &here) != 0) {
        return refuse(folder + ": " + reason(errno));
    }
    const auto home = homeTrash(&whyNot);
    if (!home) {
        return refuse(whyNot + ": there is no home trash");
    }
    struct stat trash {};
    if (::stat(nearestExisting(*home).c_str(), &trash) == 0 && trash.st_dev == here.st_dev) {
        if (::stat(home->c_str(), &trash) == 0 && !S_ISDIR(trash.st_mode)) {
            return refuse("the home trash " + *home + " is not a folder");
        }
        return TrashFolder{*home, {}};
    }
    // Another file system: its own trash, as the specification's topdir methods say (a move
    // into the home trash would be a copy across file systems, which is refused here).
    const std::string topdir = topdirOf(folder);
    if (const auto own = topdirTrash(topdir, &whyNot)) {
        return TrashFolder{*own, topdir};
    }
    return refuse(folder + " is on another file system (" + topdir + ") than the home trash " +
                  *home + ", and " + whyNot);
}

void SessionTrash::prepare(const TrashFolder& folder) const {
    // folderFor() checked what is above: HOME or XDG_DATA_HOME, or the topdir (and .Trash).
    makeFolders(folder.path);
    for (const char* sub : {"/files", "/info"}) {
        makeFolders(folder.path + sub);
    }
}

TrashFolder SessionTrash::moveToTrash(const std::vector<std::string>& files) const {
    if (files.empty()) {
        throw SessionError(SessionError::Kind::Io, "no file to move to the trash");
    }
    std::string why;
    const auto folder = folderFor(files.front(), &why);
    if (!folder) {
        throw SessionError(SessionError::Kind::Io, files.front() + ": " + why);
    }
    prepare(*folder);
    std::vector<Trashed> moved;
    try {
        for (const std::string& f : files) {
            moved.push_back(moveOne(f, *folder));
        }
    } catch (const SessionError& e) {
        // All or none: a database in the trash without its -wal would lose what the log holds.
        std::string message = e.what();
        for (auto it = moved.rbegin(); it != moved.rend(); ++it) {
            if (renameNoReplace(it->to, it->from) == 0) {
                ::unlink(it->info.c_str());
            } else {
                message += "; " + it->from + " stays in the trash as " + it->to;
            }
        }
        throw SessionError(SessionError::Kind::Io, message);
    }
    return *folder;
}

std::string SessionTrash::shownAs(const TrashFolder& folder) const {
    const std::string home = fs::path(environment_.home).lexically_normal().string();
    if (isAbsolute(home) && home != "/" && folder.path.rfind(home + "/", 0) == 0) {
        return "~" + folder.path.substr(home.size());
    }
    return folder.path;
}

} // namespace zmp::session
