#include "CancelToken.h"

namespace zmp::experiment {

void CancelToken::request(const QString& why) {
    if (!requested_.exchange(true)) {
        emit requested(why);
    }
}

} // namespace zmp::experiment
