#include "vehicle/recording_session.hpp"

namespace imu::vehicle {

ByteTap RecordingSession::tap(std::shared_ptr<RecordingSession> session) {
    return [session = std::move(session)](std::span<const std::uint8_t> bytes, bool sent) {
        if (sent)
            session->recorder_.sent(bytes);
        else if (bytes.empty())
            session->recorder_.newConnection();  // a reconnect (see ByteTap)
        else
            session->recorder_.received(bytes);
    };
}

}  // namespace imu::vehicle
