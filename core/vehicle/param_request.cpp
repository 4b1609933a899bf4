#include "vehicle/param_request.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace imu::vehicle {

bool paramValueMatches(float want, float got) {
    if (!std::isfinite(want) || !std::isfinite(got)) return false;
    constexpr float kUlps = 4 * std::numeric_limits<float>::epsilon();
    return std::abs(want - got) <= kUlps * std::max(std::abs(want), std::abs(got));
}

void ParamRequest::start(float value, double now) {
    *this = ParamRequest(policy_);
    open_ = true;
    value_ = value;
    firstSentAt_ = sentAt_ = now;
    sends_ = 1;
}

ParamRequest::Answer ParamRequest::onValue(float value, double now) {
    if (!open_ || now < firstSentAt_) return Answer::Ignored;
    answered_ = true;
    lastAnswer_ = value;
    if (paramValueMatches(value_, value)) return Answer::Matches;
    mismatch_ = value;
    ++mismatches_;
    return Answer::Differs;
}

ParamRequest::Step ParamRequest::poll(double now) {
    if (!open_ || now - sentAt_ <= policy_.timeoutS) return Step::Wait;
    if (sends_ >= policy_.maxSends) return Step::GiveUp;
    ++sends_;
    sentAt_ = now;
    return Step::Send;
}

}  // namespace imu::vehicle
