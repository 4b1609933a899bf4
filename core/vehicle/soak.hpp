#pragma once
// A soak run of the ground station's core without a window: the link and codec
// (MavlinkTelemetrySource), the vehicle state and its series, the .tlog recorder
// (RecordingSession, as the GUI records) and the host EKF (HostEstimator, stepped at display
// rate as the Host EKF dock does). sample() reads what could pile up or leak while a stream
// runs: resident memory, queue sizes and every drop counter. `imustation-cli soak` and
// scripts/soak drive it against imu-sitl --speed 0 (issue 15).
//
//   Soak soak(options);
//   soak.start(error);
//   every tick: soak.tick();  every minute: print(formatSoakSample(soak.sample()));
//   soak.stop();
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hostekf/host_estimator.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"
#include "vehicle/recording_session.hpp"
#include "vehicle/vehicle.hpp"

namespace imu::vehicle {

struct SoakOptions {
    std::string spec;                    // the link (tcp:HOST:PORT, serial:..., ...)
    std::string recordPath;              // the .tlog to record into; empty: no recording
    std::size_t seriesCapacity = 60000;  // per series, the GUI's default (60 s at 1 kHz)
};

struct SoakSample {
    double wallS = 0;    // since start()
    double streamS = 0;  // firmware time covered by the RAW_IMU the host EKF stepped
    double rssMb = 0;
    // Queues: what could pile up.
    std::size_t seriesSamples = 0;  // all series together (each a bounded ring)
    std::size_t largestSeries = 0;
    std::size_t statusTexts = 0;
    std::uint64_t hostBacklog = 0;       // RAW_IMU received, not yet stepped by the host EKF
    std::uint64_t recorderBuffered = 0;  // bytes waiting for the .tlog writer thread
    // Throughput.
    std::uint64_t frames = 0;   // good MAVLink frames received
    std::uint64_t rawImu = 0;   // stepped by the host EKF
    std::uint64_t records = 0;  // frames handed to the .tlog writer
    std::uint64_t connects = 0;
    // Dropped or damaged.
    std::uint64_t linkInboundDropped = 0;   // bytes
    std::uint64_t linkOutboundRefused = 0;  // bytes
    std::uint64_t parserDiscarded = 0;      // bytes in no frame
    std::uint64_t checksumErrors = 0;
    std::uint64_t framesLost = 0;  // sequence gaps
    std::uint64_t recordsDropped = 0;
    std::uint64_t writeErrors = 0;
    // The host EKF is stepped at display rate from the vehicle's RAW_IMU tap (4096 samples), as
    // in the GUI. When the stream outruns it (--speed 0 on a loaded machine: 11,000-26,000
    // RAW_IMU/s) the tap overwrites samples it has not read; they are counted here, and the filter
    // restarts at the gap. The link, the vehicle and the recorder lose nothing then: TCP paces
    // the stream to the link thread.
    std::uint64_t hostLost = 0;
    std::uint64_t hostRestarts = 0;
    double hostDifferenceMaxDeg = 0;  // host vs firmware attitude, last 10 s of firmware time

    // What the link, the codec and the recorder dropped or found damaged, added up (zero on a
    // healthy run; the host EKF's losses are apart, above).
    std::uint64_t dropped() const {
        return linkInboundDropped + linkOutboundRefused + parserDiscarded + checksumErrors +
               framesLost + recordsDropped + writeErrors;
    }
};

// One line: "  60.0 s  stream 1:02:03  RSS 12.3 MB  queues ... dropped ...".
std::string formatSoakSample(const SoakSample& s);

// A run's samples in short. Memory is judged from the first sample at or after `warmUpS` of
// wall time (the series rings and buffers fill first) to the last.
struct SoakSummary {
    double wallS = 0, streamS = 0;
    double rssFirstMb = 0, rssWarmMb = 0, rssEndMb = 0, rssMaxMb = 0;
    double rssGrowthMb = 0;  // rssEndMb - rssWarmMb
    std::size_t maxSeriesSamples = 0, maxStatusTexts = 0;
    std::uint64_t maxHostBacklog = 0, maxRecorderBuffered = 0;
    std::uint64_t frames = 0, dropped = 0, hostLost = 0;
};
SoakSummary summariseSoak(const std::vector<SoakSample>& samples, double warmUpS);
std::string formatSoakSummary(const SoakSummary& s);

class Soak {
  public:
    explicit Soak(SoakOptions options);
    ~Soak();
    Soak(const Soak&) = delete;
    Soak& operator=(const Soak&) = delete;

    // Opens the recording (when asked for) and starts the link; false with `error` set.
    bool start(std::string& error);
    // The display-rate work: steps the host EKF over every RAW_IMU that arrived.
    void tick();
    SoakSample sample() const;
    // Stops the link, closes the recording.
    void stop();

    Vehicle& vehicle() { return vehicle_; }
    const hostekf::HostEstimator& host() const { return host_; }

  private:
    SoakOptions options_;
    Vehicle vehicle_;
    hostekf::HostEstimator host_;
    std::unique_ptr<MavlinkTelemetrySource> source_;
    std::shared_ptr<RecordingSession> recording_;
    double startS_ = 0;
    double firstSampleS_ = -1;
};

}  // namespace imu::vehicle
