#pragma once
// What the toolbar and status bar show about the link, filled by whoever owns the link, and the
// connection state as a pilot reads it at a glance, derived from the transport state, the
// reason of the last failure and the heartbeat (classifyLink; the CLI uses it too).
#include <optional>
#include <string>

#include "link/link.hpp"
#include "link/link_failure.hpp"

namespace imu::vehicle {

enum class LinkState {
    Disconnected,
    Connecting,         // opening the transport, no failure yet
    Connected,          // open, heartbeats arriving
    Reconnecting,       // was open, the transport dropped: reopening
    NoData,             // open, no HEARTBEAT received yet
    CommunicationLost,  // open, no HEARTBEAT for kHeartbeatLostAfterS
    Failed,             // the transport cannot be opened (failure says why); still retrying
};

// No HEARTBEAT for this long: communication lost (MAVLink's usual GCS timeout).
inline constexpr double kHeartbeatLostAfterS = 3.0;
// No ATTITUDE for this long: what the instruments and the 3D view show is stale.
inline constexpr double kAttitudeStaleAfterS = 1.0;

struct LinkObservation {
    link::LinkState transport = link::LinkState::Closed;
    link::LinkFailure failure = link::LinkFailure::None;  // of the last failed open, if any
    std::optional<double> heartbeatAgeS;                  // empty: none on this connection
};

inline LinkState classifyLink(const LinkObservation& o) {
    switch (o.transport) {
        case link::LinkState::Closed:
            return LinkState::Disconnected;
        case link::LinkState::Connecting:
            return o.failure == link::LinkFailure::None ? LinkState::Connecting : LinkState::Failed;
        case link::LinkState::Lost:
            return LinkState::Reconnecting;
        case link::LinkState::Open:
            if (!o.heartbeatAgeS) return LinkState::NoData;
            return *o.heartbeatAgeS > kHeartbeatLostAfterS ? LinkState::CommunicationLost
                                                           : LinkState::Connected;
    }
    return LinkState::Disconnected;
}

struct LinkHealth {
    LinkState state = LinkState::Disconnected;
    std::string description;  // "tcp:localhost:5760", "synthetic 100 Hz"
    link::LinkFailure failure = link::LinkFailure::None;
    std::string error;  // the last failure in full, with what to do about it; "" when none
    double bytesPerS = 0;
    double framesPerS = 0;
    double lossPercent = 0;  // from sequence gaps
    unsigned long checksumErrors = 0;
    bool recording = false;
    std::string recordingPath;
};

inline const char* toString(LinkState s) {
    switch (s) {
        case LinkState::Disconnected:
            return "disconnected";
        case LinkState::Connecting:
            return "connecting";
        case LinkState::Connected:
            return "connected";
        case LinkState::Reconnecting:
            return "reconnecting";
        case LinkState::NoData:
            return "no data";
        case LinkState::CommunicationLost:
            return "communication lost";
        case LinkState::Failed:
            return "failed";
    }
    return "?";
}

}  // namespace imu::vehicle
