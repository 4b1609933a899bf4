#include "ui/link_state_view.hpp"

#include <QCoreApplication>

namespace imu::ui {
namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("LinkStateView", text);
}

const QColor kGrey(0x88, 0x88, 0x88), kAmber(0xcc, 0x88, 0x00), kGreen(0x1a, 0x8a, 0x2a),
    kRed(0xcc, 0x22, 0x22);

}  // namespace

LinkStateView describeLinkState(const vehicle::LinkHealth& h, double heartbeatAgeS,
                                const QString& spec) {
    using vehicle::LinkState;
    LinkStateView v;
    v.state = h.state;
    v.headline = QString::fromUtf8(vehicle::toString(h.state));
    const QString reason = QString::fromUtf8(link::toString(h.failure));
    const QString error = QString::fromStdString(h.error);
    switch (h.state) {
        case LinkState::Disconnected:
            v.color = kGrey;
            break;
        case LinkState::Connecting:
            v.color = kAmber;
            v.detail = spec;
            break;
        case LinkState::Connected:
            v.color = kGreen;
            v.detail = spec;
            break;
        case LinkState::NoData:
            v.color = kAmber;
            v.detail = tr("no heartbeat yet");
            v.explanation =
                h.bytesPerS > 0 && h.framesPerS == 0
                    ? tr("%1 is open and bytes arrive, but no MAVLink frame: wrong baud "
                         "rate, or not the IMU?")
                          .arg(spec)
                    : tr("%1 is open, waiting for the IMU's first heartbeat").arg(spec);
            break;
        case LinkState::CommunicationLost:
            v.color = kRed;
            v.detail = tr("no heartbeat for %1 s").arg(heartbeatAgeS, 0, 'f', 0);
            v.explanation = tr("Communication lost: no heartbeat from the IMU for %1 s (the link "
                               "is open)")
                                .arg(heartbeatAgeS, 0, 'f', 1);
            break;
        case LinkState::Failed:
            v.color = kRed;
            if (h.failure != link::LinkFailure::Other && !reason.isEmpty())
                v.headline = tr("failed: %1").arg(reason);
            v.detail = tr("retrying");
            v.explanation = tr("Cannot connect: %1 (retrying)").arg(error.isEmpty() ? spec : error);
            break;
        case LinkState::Reconnecting:
            v.color = kAmber;
            v.detail = h.failure != link::LinkFailure::None && h.failure != link::LinkFailure::Other
                           ? reason
                           : spec;
            v.explanation = tr("Link lost: %1 (reconnecting)").arg(error.isEmpty() ? spec : error);
            break;
    }
    return v;
}

}  // namespace imu::ui
