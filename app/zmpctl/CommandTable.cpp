#include "Command.h"

#include <array>

namespace zmp::cli {

int runInfo(const QStringList& arguments);
int runSession(const QStringList& arguments);

std::span<const Command> commands() {
    static const std::array table{
        Command{"info", "Versions of zmpctl and of the libraries it runs on.", &runInfo},
        Command{"session", "A recorded session: info, export (CSV), metrics (eqs. 12-13).",
                &runSession},
    };
    return table;
}

} // namespace zmp::cli
