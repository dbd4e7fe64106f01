#include "Command.h"

#include <array>

namespace zmp::cli {

int runInfo(const QStringList& arguments);
int runFilter(const QStringList& arguments);
int runCop(const QStringList& arguments);

std::span<const Command> commands() {
    static const std::array table{
        Command{"info", "Versions of zmpctl and of the libraries it runs on.", &runInfo},
        Command{"filter", "Butterworth low-pass of the columns of a CSV table.", &runFilter},
        Command{"cop", "Foot forces and centres of pressure from raw force-sensor readings.",
                &runCop},
    };
    return table;
}

} // namespace zmp::cli
