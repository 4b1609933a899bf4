#pragma once
// What the status bar shows about the link, filled by whoever owns the link.
#include <string>

namespace imu::vehicle {

enum class LinkState { Disconnected, Connecting, Connected, Reconnecting };

struct LinkHealth {
    LinkState state = LinkState::Disconnected;
    std::string description;  // "tcp:localhost:5760", "synthetic 100 Hz"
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
    }
    return "?";
}

}  // namespace imu::vehicle
