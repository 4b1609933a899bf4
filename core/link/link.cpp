#include "link/link.hpp"

namespace imu::link {

const char* toString(LinkState state) {
    switch (state) {
        case LinkState::Closed:
            return "closed";
        case LinkState::Connecting:
            return "connecting";
        case LinkState::Open:
            return "open";
        case LinkState::Lost:
            return "lost";
    }
    return "?";
}

std::string Link::lastError() const {
    std::lock_guard lock(errorMutex_);
    return lastError_;
}

void Link::setError(std::string message) {
    std::lock_guard lock(errorMutex_);
    lastError_ = std::move(message);
}

}  // namespace imu::link
