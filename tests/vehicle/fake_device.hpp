#pragma once
// A fake device for the calibration write-back: RAM and stored parameter sets, PARAM_SET with the
// firmware's ranges and echo, PARAM_REQUEST_READ, MAV_CMD_PREFLIGHT_STORAGE write; and a link
// between it and the write-back that drops a share of the frames each way and delays the rest.
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <random>
#include <string>

#include "app/param_table.hpp"
#include "protocol/enums.hpp"
#include "vehicle/calibration_writeback.hpp"

namespace imu::test {

struct FakeDevice {
    std::map<std::string, float> ram, stored;
    std::map<std::string, std::pair<float, float>> range;  // name -> min, max
    uint8_t storageResult = mavlink::MAV_RESULT_ACCEPTED;  // of a storage write
    int sets = 0, reads = 0, stores = 0;

    FakeDevice() {
        const float values[6] = {1.0f, 1.02f, 0.98f, 3.5f, -7.25f, 12.0f};
        for (std::size_t i = 0; i < 6; ++i) add(vehicle::kMagCalParamNames[i], values[i]);
        add("MAG_DEC", -1.74f);
    }
    // A parameter of the firmware's table with its range.
    void add(const std::string& name, float value) {
        const fw::app::ParamDef* def = fw::app::findParamDef(name);
        ram[name] = stored[name] = value;
        range[name] = {def->min, def->max};
    }
};

// Frames in flight, both directions. Drop probability per frame, latency uniform in
// [minLatency, maxLatency]; the order of frames in one direction is kept (a serial link).
class LossyLink : public vehicle::CalibrationTransport {
  public:
    LossyLink(FakeDevice& device, uint64_t seed, double dropUp, double dropDown)
        : device_(device), rng_(seed), dropUp_(dropUp), dropDown_(dropDown) {}

    double minLatency = 0.005, maxLatency = 0.06;
    bool linkUp = true;  // false: everything is lost
    double now = 0;

    void sendParamRead(const std::string& name) override {
        up([this, name] {
            ++device_.reads;
            const auto it = device_.ram.find(name);
            if (it != device_.ram.end()) answer(name, it->second);
        });
    }
    void sendParamSet(const std::string& name, float value) override {
        up([this, name, value] {
            ++device_.sets;
            auto it = device_.ram.find(name);
            if (it == device_.ram.end()) return;
            const auto r = device_.range[name];
            if (value >= r.first && value <= r.second) it->second = value;
            answer(name, it->second);  // echo: the value now held
        });
    }
    void sendStorageWrite() override {
        up([this] {
            ++device_.stores;
            if (device_.storageResult == mavlink::MAV_RESULT_ACCEPTED) device_.stored = device_.ram;
            const uint8_t result = device_.storageResult;
            down([this, result] {
                ack_(vehicle::CommandAckInput{mavlink::MAV_CMD_PREFLIGHT_STORAGE, result, 0});
            });
        });
    }

    // Delivers everything due at `t`.
    void run(double t, const std::function<void(const vehicle::ParamValueInput&)>& onParam,
             const std::function<void(const vehicle::CommandAckInput&)>& onAck) {
        now = t;
        param_ = onParam;
        ack_ = onAck;
        deliver(toDevice_, t);
        deliver(toHost_, t);
    }
    // Something the device sends on its own (a stale echo, a broadcast).
    void inject(const vehicle::ParamValueInput& m) {
        down([this, m] { param_(m); });
    }

  private:
    struct InFlight {
        double at;
        std::function<void()> action;
    };
    void up(std::function<void()> action) { queue(toDevice_, dropUp_, std::move(action)); }
    void down(std::function<void()> action) { queue(toHost_, dropDown_, std::move(action)); }
    void answer(const std::string& name, float value) {
        down([this, name, value] {
            param_(vehicle::ParamValueInput{name, value, mavlink::MAV_PARAM_TYPE_REAL32, 0, 0});
        });
    }
    void queue(std::deque<InFlight>& q, double drop, std::function<void()> action) {
        if (!linkUp || std::uniform_real_distribution<double>(0, 1)(rng_) < drop) return;
        double at = now + std::uniform_real_distribution<double>(minLatency, maxLatency)(rng_);
        if (!q.empty()) at = std::max(at, q.back().at);
        q.push_back({at, std::move(action)});
    }
    void deliver(std::deque<InFlight>& q, double t) {
        while (!q.empty() && q.front().at <= t) {
            auto action = std::move(q.front().action);
            q.pop_front();
            action();
        }
    }

    FakeDevice& device_;
    std::mt19937_64 rng_;
    double dropUp_, dropDown_;
    std::deque<InFlight> toDevice_, toHost_;
    std::function<void(const vehicle::ParamValueInput&)> param_ = [](const auto&) {};
    std::function<void(const vehicle::CommandAckInput&)> ack_ = [](const auto&) {};
};

}  // namespace imu::test
