#include "vehicle/parameter_client.hpp"

#include <algorithm>
#include <cmath>

namespace imu::vehicle {

const char* toString(FetchState s) {
    switch (s) {
        case FetchState::Idle:
            return "idle";
        case FetchState::Listing:
            return "listing";
        case FetchState::FillingGaps:
            return "re-requesting missing";
        case FetchState::Complete:
            return "complete";
        case FetchState::Failed:
            return "failed";
    }
    return "?";
}

ParameterClient::ParameterClient(ParameterTransport& transport, ParameterClientSettings settings)
    : transport_(transport), settings_(settings) {}

void ParameterClient::fetchAll(double now) {
    state_ = FetchState::Listing;
    message_ = "requesting the parameter list";
    expected_ = 0;
    receivedIndices_.clear();
    readRetries_.clear();
    listRetries_ = 0;
    lastActivity_ = now;
    transport_.sendRequestList();
    ++requestsSent_;
}

void ParameterClient::setParameter(const std::string& name, float value, uint8_t type, double now) {
    PendingSet& p = pendingSets_[name];
    p = PendingSet{type, ParamRequest({settings_.setTimeoutS, settings_.maxSetRetries + 1})};
    p.request.start(value, now);
    transport_.sendSet(name, value, type);
    ++requestsSent_;
}

void ParameterClient::onParamValue(const ParamValueInput& m, double now) {
    values_[m.name] = m;
    if (state_ == FetchState::Listing || state_ == FetchState::FillingGaps) {
        if (m.count > 0 && m.index < m.count) {
            expected_ = m.count;
            receivedIndices_.insert(m.index);
            readRetries_.erase(m.index);
            lastActivity_ = now;
            if (receivedIndices_.size() >= expected_) {
                state_ = FetchState::Complete;
                message_ = "all " + std::to_string(expected_) + " parameters received";
            }
        }
    }
    const auto it = pendingSets_.find(m.name);
    if (it == pendingSets_.end()) return;
    ParamRequest& r = it->second.request;
    if (r.onValue(m.value, now) == ParamRequest::Answer::Matches) {
        outcomes_.push_back(
            {m.name, r.value(), m.value, true, true, r.sends(), "verified by echo"});
        pendingSets_.erase(it);
    }
    // A different echo may be an older broadcast; the timeout decides.
}

void ParameterClient::sendReadRound(double now) {
    std::size_t sent = 0;
    for (uint16_t i = 0; i < expected_ && sent < settings_.readsPerRound; ++i) {
        if (receivedIndices_.count(i)) continue;
        int& tries = readRetries_[i];
        if (tries >= settings_.maxReadRetries) {
            fail("parameter index " + std::to_string(i) + " not received after " +
                 std::to_string(tries) + " PARAM_REQUEST_READ; " +
                 std::to_string(receivedIndices_.size()) + " of " + std::to_string(expected_) +
                 " received");
            return;
        }
        ++tries;
        transport_.sendRequestRead(i);
        ++requestsSent_;
        ++sent;
    }
    lastActivity_ = now;
}

void ParameterClient::fail(std::string message) {
    state_ = FetchState::Failed;
    message_ = std::move(message);
}

void ParameterClient::tick(double now) {
    if (state_ == FetchState::Listing && now - lastActivity_ > settings_.listTimeoutS) {
        if (expected_ == 0) {
            if (listRetries_ >= settings_.maxListRetries) {
                fail("no answer to PARAM_REQUEST_LIST after " + std::to_string(listRetries_ + 1) +
                     " tries: is the link up?");
            } else {
                ++listRetries_;
                lastActivity_ = now;
                transport_.sendRequestList();
                ++requestsSent_;
            }
        } else {
            state_ = FetchState::FillingGaps;
            message_ = "re-requesting missing parameters";
            sendReadRound(now);
        }
    } else if (state_ == FetchState::FillingGaps && now - lastActivity_ > settings_.readTimeoutS) {
        sendReadRound(now);
    }

    for (auto it = pendingSets_.begin(); it != pendingSets_.end();) {
        PendingSet& p = it->second;
        const ParamRequest& r = p.request;
        const ParamRequest::Step step = p.request.poll(now);
        if (step == ParamRequest::Step::GiveUp) {
            SetOutcome o{it->first, r.value(), r.lastAnswer(), false, r.answered(), r.sends(), {}};
            o.message = r.answered() ? "the vehicle answers " + std::to_string(r.lastAnswer()) +
                                           " instead of " + std::to_string(r.value()) +
                                           " (out of range or read-only?)"
                                     : "no echo after " + std::to_string(r.sends()) + " PARAM_SET";
            outcomes_.push_back(std::move(o));
            it = pendingSets_.erase(it);
            continue;
        }
        if (step == ParamRequest::Step::Send) {
            transport_.sendSet(it->first, r.value(), p.type);
            ++requestsSent_;
        }
        ++it;
    }
}

FetchProgress ParameterClient::progress() const {
    return {state_, receivedIndices_.size(), expected_, requestsSent_, message_};
}

std::vector<uint16_t> ParameterClient::missingIndices() const {
    std::vector<uint16_t> out;
    for (uint16_t i = 0; i < expected_; ++i)
        if (!receivedIndices_.count(i)) out.push_back(i);
    return out;
}

std::vector<SetOutcome> ParameterClient::takeSetOutcomes() {
    std::vector<SetOutcome> out;
    out.swap(outcomes_);
    return out;
}

}  // namespace imu::vehicle
