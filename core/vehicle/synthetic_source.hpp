#pragma once
// A synthetic IMU: a smooth, known attitude and the sensor readings that go with it, GPS on a
// small circle, heartbeat, sensor health, status texts and a small parameter server, pushed into
// a Vehicle from its own thread at a chosen rate: the load generator of `imustation --bench`
// (the GUI itself shows the firmware, imu-sitl or a board, over a link).
#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include "vehicle/parameter_client.hpp"
#include "vehicle/telemetry_source.hpp"
#include "vehicle/vehicle.hpp"

namespace imu::vehicle {

struct SyntheticSettings {
    double rateHz = 100;  // attitude and IMU messages per second
    double gpsRateHz = 5;
    double originLatDeg = 21.0285;  // GPS circle centre: Hanoi, like the simulator
    double originLonDeg = 105.8542;
    double originAltM = 15;
    double circleRadiusM = 25;
    bool gpsFix = true;
    unsigned seed = 1;
    double noise = 1.0;  // scale of the sensor noise (0: clean)
};

class SyntheticSource : public TelemetrySource, private ParameterTransport {
  public:
    SyntheticSource(Vehicle& vehicle, SyntheticSettings settings = {});
    ~SyntheticSource() override;

    bool start(std::string& error) override;
    void stop() override;
    std::string description() const override;

    // The truth the generator follows, t in seconds since start.
    static AttitudeInput attitudeAt(double t);
    unsigned long messagesSent() const { return messagesSent_.load(); }

  private:
    void run();
    void step(double t, double now);
    void serveParameters(double now);
    void publishHealth(double now);
    // ParameterTransport: requests from the client, answered on the generator thread.
    void sendRequestList() override;
    void sendRequestRead(uint16_t index) override;
    void sendSet(const std::string& name, float value, uint8_t type) override;
    ParamValueInput paramAt(uint16_t index) const;

    Vehicle& vehicle_;
    SyntheticSettings settings_;
    std::thread thread_;
    std::atomic<bool> running_{false};
    std::atomic<unsigned long> messagesSent_{0};
    std::mt19937 rng_;
    std::normal_distribution<double> gauss_{0.0, 1.0};
    double startedAt_ = 0;
    double nextGps_ = 0, nextSlow_ = 0, nextText_ = 0;
    // Link figures, over one-second windows.
    double windowStart_ = 0;
    unsigned long windowBytes_ = 0, windowFrames_ = 0;
    double bytesPerS_ = 0, framesPerS_ = 0;

    std::mutex paramMutex_;
    std::map<std::string, ParamValueInput> params_;  // the vehicle's own table
    std::deque<int> paramRequests_;                  // index, or -1 for the whole list
};

}  // namespace imu::vehicle
