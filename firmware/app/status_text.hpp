#pragma once
// STATUSTEXT replies: the firmware's events and protocol answers in words, queued as replies so a
// full COM2 delays them instead of losing them.
#include <cstddef>
#include <cstdint>

#include "app/mavlink_tx.hpp"
#include "protocol/msg_system.hpp"

namespace imu::fw::app {

// `severity` is a MAV_SEVERITY; `text` is cut at STATUSTEXT's 50 characters.
inline bool sendStatusText(MavlinkTx& tx, uint8_t severity, const char* text) {
    mavlink::msg::Statustext m;
    m.severity = severity;
    for (size_t k = 0; k < m.text.size() && text[k] != '\0'; ++k) m.text[k] = text[k];
    return tx.send(m, Priority::Reply);
}

}  // namespace imu::fw::app
