#include "Command.h"

#include <array>

namespace zmp::cli {

int runInfo(const QStringList& arguments);
int runSvr(const QStringList& arguments);

std::span<const Command> commands() {
    static const std::array table{
        Command{"info", "Versions of zmpctl and of the libraries it runs on.", &runInfo},
        Command{"svr", "SVR controller models: train, predict, info.", &runSvr},
    };
    return table;
}

} // namespace zmp::cli
