#include "DisplayGuard.h"

#include "CliOptions.h"

#include <QtGlobal>

#include <cstdio>
#include <cstdlib>

namespace zmp::app {

namespace {

QtMessageHandler previous = nullptr;

void onMessage(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (type != QtFatalMsg) {
        if (previous) {
            previous(type, context, message);
        }
        return;
    }
    // Qt's own lines (which plugins it tried) are printed before the fatal one, so the cause is
    // on the terminal above ours.
    std::fprintf(stderr,
                 "zmp-console: %s\nzmp-console: no display could be opened: set DISPLAY (or "
                 "WAYLAND_DISPLAY) to a running display, or QT_QPA_PLATFORM=offscreen to run "
                 "without one\n",
                 qPrintable(message));
    std::fflush(stderr);
    std::_Exit(cli::NoDisplay); // before Qt aborts
}

} // namespace

DisplayGuard::DisplayGuard() {
    previous = qInstallMessageHandler(onMessage);
}

DisplayGuard::~DisplayGuard() {
    qInstallMessageHandler(previous);
    previous = nullptr;
}

} // namespace zmp::app
