#pragma once
// Everything the views read about one connected IMU: its state, the plot series, per-message
// statistics, link health and the parameter client. Sources (a link with the codec, or the
// synthetic generator) push decoded messages in from their own thread; views read snapshots.
#include <memory>
#include <mutex>
#include <vector>

#include "vehicle/link_health.hpp"
#include "vehicle/message_stats.hpp"
#include "vehicle/parameter_client.hpp"
#include "vehicle/sample_tap.hpp"
#include "vehicle/series_store.hpp"
#include "vehicle/vehicle_state.hpp"

namespace imu::vehicle {

// A decoded message with the ground-station time it arrived at.
template <typename Input>
struct Received {
    double now = 0;
    Input value{};
};

class Vehicle {
  public:
    explicit Vehicle(std::size_t seriesCapacity = 60000);

    // Decoded messages: update the state and the series (message statistics are recorded
    // separately, by whoever has the message's fields: messages().record(...)).
    void ingest(const HeartbeatInput& m, double now);
    void ingest(const SysStatusInput& m, double now);
    void ingest(const AttitudeInput& m, double now);
    void ingest(const ScaledImuInput& m, double now);
    void ingest(const RawImuInput& m, double now);
    void ingest(const GpsInput& m, double now);
    void ingest(const GyroBiasInput& m, double now);
    void ingest(const StatusTextInput& m, double now);
    void ingest(const ParamValueInput& m, double now);
    void ingest(const CommandAckInput& m, double now);

    VehicleState& state() { return state_; }
    const VehicleState& state() const { return state_; }
    SeriesStore& series() { return series_; }
    const SeriesStore& series() const { return series_; }
    // Every RAW_IMU and SCALED_IMU, for readers that must see each one (see SampleTap).
    const SampleTap<Received<RawImuInput>>& rawImuTap() const { return rawImuTap_; }
    const SampleTap<Received<ScaledImuInput>>& scaledImuTap() const { return scaledImuTap_; }
    MessageStats& messages() { return messages_; }
    const MessageStats& messages() const { return messages_; }

    void setLinkHealth(const LinkHealth& h);
    LinkHealth linkHealth() const;

    // Parameters (thread-safe wrappers over ParameterClient). Without a transport they do nothing.
    void setParameterTransport(ParameterTransport* transport);
    void fetchParameters(double now);
    void setParameter(const std::string& name, float value, uint8_t type, double now);
    void tickParameters(double now);
    FetchProgress parameterProgress() const;
    std::vector<SetOutcome> takeSetOutcomes();

  private:
    VehicleState state_;
    SeriesStore series_;
    SampleTap<Received<RawImuInput>> rawImuTap_;
    SampleTap<Received<ScaledImuInput>> scaledImuTap_;
    MessageStats messages_;
    mutable std::mutex healthMutex_;
    LinkHealth health_;
    mutable std::mutex paramMutex_;
    std::unique_ptr<ParameterClient> params_;
};

}  // namespace imu::vehicle
