#include "live_link.hpp"

#include <chrono>
#include <thread>

#include "command.hpp"
#include "vehicle/clock.hpp"

namespace imu::cli {

namespace {
constexpr auto kPoll = std::chrono::milliseconds(20);
}

LiveLink::LiveLink() : vehicle_(1000) {}

LiveLink::~LiveLink() {
    close();
}

void LiveLink::close() {
    if (source_) source_->stop();
}

int LiveLink::open(const std::string& spec, double timeoutS, std::string& error) {
    source_ = vehicle::MavlinkTelemetrySource::fromSpec(spec, vehicle_, error);
    if (!source_) return kExitUsage;
    if (!source_->start(error)) return kExitNoLink;
    const double deadline = vehicle::monotonicSeconds() + timeoutS;
    while (vehicle::monotonicSeconds() < deadline) {
        if (source_->linkStats().frames > 0) return kExitOk;
        if (source_->linkState() != link::LinkState::Open && !source_->lastError().empty()) {
            error = "no link to " + source_->description() + ": " + source_->lastError();
            return kExitNoLink;
        }
        std::this_thread::sleep_for(kPoll);
    }
    error = "no MAVLink frame from " + source_->description() + " within " +
            std::to_string(int(timeoutS + 0.5)) + " s" +
            (source_->linkState() == link::LinkState::Open ? " (the link is open but silent)" : "");
    return kExitNoLink;
}

int LiveLink::waitForParameters(double timeoutS, std::string& error) {
    const double deadline = vehicle::monotonicSeconds() + timeoutS;
    while (vehicle::monotonicSeconds() < deadline) {
        const auto p = vehicle_.parameterProgress();
        if (p.state == vehicle::FetchState::Complete) return kExitOk;
        if (p.state == vehicle::FetchState::Failed) {
            error = "parameters not received: " + p.message;
            return kExitNoLink;
        }
        std::this_thread::sleep_for(kPoll);
    }
    const auto p = vehicle_.parameterProgress();
    error = "parameters not received within " + std::to_string(int(timeoutS + 0.5)) + " s (" +
            std::to_string(p.received) + " of " +
            (p.expected ? std::to_string(p.expected) : std::string("?")) + ")";
    return kExitNoLink;
}

std::string LiveLink::statusTextsSince(double since, const std::string& containing) const {
    std::string out;
    for (const auto& t : vehicle_.state().snapshot().statusTexts) {
        if (t.receivedAt < since) continue;
        if (!containing.empty() && t.text.find(containing) == std::string::npos) continue;
        if (out == t.text || out.find("; " + t.text) != std::string::npos ||
            out.rfind(t.text + "; ", 0) == 0)
            continue;  // a retry's repeat
        out += (out.empty() ? "" : "; ") + t.text;
    }
    return out;
}

}  // namespace imu::cli
