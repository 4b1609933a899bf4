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

void Link::setState(LinkState state) {
    state_.store(state);
    if (state != LinkState::Open) return;
    std::lock_guard lock(errorMutex_);
    failure_ = LinkFailure::None;
}

LinkFailure Link::failure() const {
    std::lock_guard lock(errorMutex_);
    return failure_;
}

void Link::setError(std::string message, LinkFailure failure) {
    std::lock_guard lock(errorMutex_);
    lastError_ = std::move(message);
    failure_ = failure;
}

}  // namespace imu::link
