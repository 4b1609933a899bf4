#pragma once
// The real telemetry source: a link (serial, pseudo-terminal, TCP, UDP) on its own LinkRunner
// thread, the MAVLink parser, and the adapter into the Vehicle. It keeps LinkStats for the status
// bar, serves the parameter client (PARAM_REQUEST_LIST / READ / SET as GCS 255:190), fetches the
// parameters once the vehicle speaks after each (re)connect, and retries a failed fetch.
//
// Threads: the runner thread parses and ingests; a small ticker thread drives parameter
// timeouts and publishes link health. Nothing here runs on the caller's (GUI) thread.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "link/link_runner.hpp"
#include "link/link_spec.hpp"
#include "link/link_stats.hpp"
#include "link/mavlink_forwarder.hpp"
#include "link/mavlink_monitor.hpp"
#include "link/replay_link.hpp"
#include "protocol/encoder.hpp"
#include "protocol/enums.hpp"
#include "vehicle/mavlink_adapter.hpp"
#include "vehicle/parameter_client.hpp"
#include "vehicle/telemetry_source.hpp"
#include "vehicle/vehicle.hpp"

namespace imu::vehicle {

struct MavlinkSourceOptions {
    uint8_t gcsSystemId = 255;
    uint8_t gcsComponentId = mavlink::MAV_COMP_ID_MISSIONPLANNER;
    double tickIntervalS = 0.05;  // parameter timeouts and health publishing
    double refetchAfterFailureS = 5;
    std::chrono::milliseconds reconnectInterval{200};
    // Peers that get every frame from the IMU and may talk to it (README "Forwarding").
    std::vector<link::ForwardTarget> forwards;
};

struct MavlinkSourceCounters {
    unsigned long connects = 0;          // link opens (1 + reconnects)
    unsigned long parameterFetches = 0;  // PARAM_REQUEST_LIST rounds started by the source
    unsigned long framesSent = 0;
    unsigned long framesRefused = 0;  // outbound queue full
};

// Sees every byte the source receives (sent = false, on the link thread) and every frame it
// sends (sent = true, on the sender's thread), e.g. to record them. Must not block. At every
// (re)connect, before the first byte of the new connection, it is called with no bytes and
// sent = false: a tap that parses drops its partial frame there.
using ByteTap = std::function<void(std::span<const std::uint8_t> bytes, bool sent)>;

class MavlinkTelemetrySource : public TelemetrySource, private ParameterTransport {
  public:
    MavlinkTelemetrySource(Vehicle& vehicle, link::LinkSpec spec,
                           MavlinkSourceOptions options = {});
    ~MavlinkTelemetrySource() override;

    // Parses `spec` (serial:DEV:BAUD|auto, tcp:HOST:PORT, udp:PORT, ...); null and `error` set
    // when it is malformed.
    static std::unique_ptr<MavlinkTelemetrySource> fromSpec(const std::string& spec,
                                                            Vehicle& vehicle, std::string& error,
                                                            MavlinkSourceOptions options = {});

    bool start(std::string& error) override;
    void stop() override;
    std::string description() const override;

    link::LinkState linkState() const;
    std::string lastError() const;
    link::LinkStatsSnapshot linkStats() const { return stats_.snapshot(); }
    link::LinkRunnerCounters runnerCounters() const;
    MavlinkSourceCounters counters() const;
    mavlink::ParserStats parserStats() const;

    // The forward peers' counters (empty without --forward).
    std::vector<link::ForwardPeerCounters> forwardCounters() const;
    // Before start(): replaces the forward peers of the options.
    void setForwards(std::vector<link::ForwardTarget> forwards) {
        options_.forwards = std::move(forwards);
    }

    // Installs (or, with an empty tap, removes) the byte tap; any thread, any time.
    void setByteTap(ByteTap tap);
    // The replay link of a replay:PATH source while it runs (play, pause, seek); null otherwise.
    link::ReplayLink* replayLink() const { return replay_; }
    bool isReplay() const { return spec_.kind == link::LinkKind::Replay; }

    // Sends any message to the vehicle (COMMAND_LONG, ...), framed as the GCS.
    template <typename M>
    bool send(const M& message) {
        std::array<std::uint8_t, mavlink::kMaxFrameLength> frame{};
        std::size_t n = 0;
        {
            std::lock_guard lock(sendMutex_);
            n = encoder_.encode(message, frame);
        }
        return queue(std::span<const std::uint8_t>(frame.data(), n));
    }

  private:
    void onBytes(std::span<const std::uint8_t> bytes);
    void onState(link::LinkState state, const std::string& error);
    void tickLoop();
    void publishHealth();
    bool queue(std::span<const std::uint8_t> frame);
    // ParameterTransport (called with the Vehicle's parameter lock held).
    void sendRequestList() override;
    void sendRequestRead(uint16_t index) override;
    void sendSet(const std::string& name, float value, uint8_t type) override;

    Vehicle& vehicle_;
    link::LinkSpec spec_;
    MavlinkSourceOptions options_;
    link::LinkStats stats_;
    std::unique_ptr<link::LinkRunner> runner_;
    std::unique_ptr<link::MavlinkForwarder> forwarder_;

    // Runner thread only (reset on each connect).
    std::unique_ptr<link::MavlinkStatsTap> tap_;
    MavlinkAdapter adapter_;
    bool fetchOnFirstFrame_ = false;

    mutable std::mutex sendMutex_;
    mavlink::Encoder encoder_;
    std::atomic<uint8_t> targetSystem_{0}, targetComponent_{0};

    mutable std::mutex mutex_;  // counters, parser stats copy, stop flag
    std::condition_variable wake_;
    bool stopping_ = false;
    MavlinkSourceCounters counters_;
    mavlink::ParserStats parserStats_{};
    std::atomic<bool> fetchRequested_{false};
    double failedSince_ = -1;
    std::thread ticker_;
    std::atomic<bool> running_{false};
    link::ReplayLink* replay_ = nullptr;  // owned by runner_

    std::shared_ptr<const ByteTap> currentByteTap() const;
    mutable std::mutex tapMutex_;
    std::shared_ptr<const ByteTap> byteTap_;
};

}  // namespace imu::vehicle
