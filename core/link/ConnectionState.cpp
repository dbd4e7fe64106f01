#include "link/ConnectionState.h"

namespace zmp::link {

const char* toString(ConnectionState::Phase phase) {
    switch (phase) {
    case ConnectionState::Phase::Disconnected:
        return "disconnected";
    case ConnectionState::Phase::Connecting:
        return "connecting";
    case ConnectionState::Phase::Connected:
        return "connected";
    case ConnectionState::Phase::Lost:
        return "lost";
    case ConnectionState::Phase::Reconnecting:
        return "reconnecting";
    case ConnectionState::Phase::Refused:
        return "refused";
    }
    return "disconnected";
}

} // namespace zmp::link
