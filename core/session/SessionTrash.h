#pragma once

#include <optional>
#include <string>
#include <vector>

namespace zmp::session {

/// One trash folder of the freedesktop.org Trash specification (1.0), the one a desktop's file
/// manager shows: the user's home trash ($XDG_DATA_HOME/Trash) or, for a file on another file
/// system, that file system's $topdir/.Trash/$uid or $topdir/.Trash-$uid.
struct TrashFolder {
    std::string path;   ///< the trash folder (its files/ and info/ are inside)
    std::string topdir; ///< the file system's top folder; empty for the home trash
};

/// Moves sessions to the desktop's trash, as the Trash specification says, and never anywhere
/// else. QFile::moveToTrash() is not used: where it finds no home trash to make (HOME unset, a
/// HOME without ~/.local/share, an XDG_DATA_HOME that is relative or missing) it still answers
/// true, having made files/ and info/ in the current folder and moved the file there (Qt 6.4,
/// qfilesystemengine_unix.cpp: an empty trash path is taken as QDir("."), which exists). Here:
/// - the home trash is $XDG_DATA_HOME/Trash when XDG_DATA_HOME is absolute and exists (a
///   relative one is ignored, as the XDG base directory specification says), else
///   $HOME/.local/share/Trash under a HOME that is an absolute, existing folder; it and the
///   missing folders below HOME are made (0700) when needed;
/// - a file on another file system than the home trash goes to its $topdir/.Trash/$uid (when
///   $topdir/.Trash is a folder, not a link, with its sticky bit) or $topdir/.Trash-$uid (made
///   when $topdir is writable; an existing one must be this user's own folder, not a link);
/// - otherwise there is no trash for the file, and nothing is made anywhere.
/// Each file gets its information file (info/NAME.trashinfo, made exclusively so that two
/// programs never take one name) before it moves; a move never replaces a file in the trash.
class SessionTrash {
public:
    /// What the trash depends on: the process's environment, or a test's.
    struct Environment {
        std::string home;     ///< $HOME
        std::string dataHome; ///< $XDG_DATA_HOME
        unsigned uid = 0;     ///< the user's numeric id (the topdir trash's name)
        static Environment fromProcess();
    };

    explicit SessionTrash(Environment environment = Environment::fromProcess());

    /// The trash `file` would go to; none, with *why (naming what is missing), when there is no
    /// trash for it. Makes nothing.
    std::optional<TrashFolder> folderFor(const std::string& file, std::string* why = nullptr) const;

    /// Moves `files` (one session: the database and its SQLite companions, all in one folder)
    /// into the trash folderFor() names, in the order given: all of them, or none (the ones
    /// moved are put back). Returns the trash. Throws SessionError (Io) saying why, with every
    /// file where it was; when there is no trash for them, nothing was made.
    TrashFolder moveToTrash(const std::vector<std::string>& files) const;

    /// The trash as the operator is told it: with the home folder as "~" (~/.local/share/Trash).
    std::string shownAs(const TrashFolder& folder) const;

private:
    /// The home trash's path, or none with *why.
    std::optional<std::string> homeTrash(std::string* why) const;
    /// $topdir's trash this user may use, or none with *why.
    std::optional<std::string> topdirTrash(const std::string& topdir, std::string* why) const;
    /// Makes the trash folder and its files/ and info/ (the home trash: the missing folders
    /// below HOME too). Throws SessionError (Io).
    void prepare(const TrashFolder& folder) const;

    Environment environment_;
};

} // namespace zmp::session
