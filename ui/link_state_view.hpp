#pragma once
// The connection state in words and colour, as the toolbar and the status bar show it:
// "● failed: connection refused — retrying" in the toolbar, the full reason and its fix
// ("/dev/ttyACM0 belongs to group 'dialout': add yourself with 'sudo usermod ...'") in the
// status bar.
#include <QColor>
#include <QString>

#include "vehicle/link_health.hpp"

namespace imu::ui {

struct LinkStateView {
    vehicle::LinkState state = vehicle::LinkState::Disconnected;
    QString headline;     // "connected", "failed: permission denied", "communication lost"
    QString detail;       // "tcp:127.0.0.1:5760", "retrying", "no heartbeat for 4 s"
    QString explanation;  // the whole story when something is wrong; empty when all is well
    QColor color;
    bool operator==(const LinkStateView&) const = default;
};

// heartbeatAgeS < 0: none received. spec: what the user asked to connect to.
LinkStateView describeLinkState(const vehicle::LinkHealth& health, double heartbeatAgeS,
                                const QString& spec);

}  // namespace imu::ui
