#pragma once
// A simulated u-blox 5 on COM1: each GPS fix of the simulator becomes RMC, VTG and GGA sentences
// (GSA and GSV once a second), with correct checksums; no-fix sentences when the fix is not
// valid. UTC is a fixed start date plus the simulation time.
#include <algorithm>
#include <cstdint>
#include <string>

#include "sim/gps_fix.hpp"

namespace imu::fw::host {

struct UtcStart {
    int year = 2026, month = 12, day = 13;
    double secondsOfDay = 3 * 3600.0;  // 03:00:00 UTC
};

class NmeaGenerator {
  public:
    explicit NmeaGenerator(UtcStart start = {}) : start_(start) {}

    // The sentences of one epoch, in u-blox order (CR LF line ends).
    std::string epoch(const sim::GpsFix& fix);

    // '$' + body + '*' + checksum + CR LF.
    static std::string sentence(const std::string& body);
    static uint8_t checksum(const std::string& body);

  private:
    std::string timeField(double t) const;
    std::string dateField(double t) const;

    UtcStart start_;
    long lastSlowSecond_ = -1;
};

// Bytes released to a UART's receive side at a baud rate's pace (10 bits per byte), in
// simulated time.
class PacedFeed {
  public:
    explicit PacedFeed(uint32_t baud) : baud_(baud) {}
    void push(const std::string& bytes) { pending_ += bytes; }
    void push(const std::string& bytes, size_t maxPending) {
        if (pending_.size() - sent_ + bytes.size() > maxPending) {
            ++overflows_;
            return;
        }
        push(bytes);
    }
    // The bytes due by `nowUs`.
    std::string release(uint64_t nowUs) {
        if (!started_) {
            started_ = true;
            lastUs_ = nowUs;
        }
        const uint64_t due = (nowUs - lastUs_) * baud_ / 10 / 1000000;
        if (due == 0) return {};
        lastUs_ += due * 10 * 1000000 / baud_;
        const size_t n = static_cast<size_t>(std::min<uint64_t>(due, pending_.size() - sent_));
        std::string out = pending_.substr(sent_, n);
        sent_ += n;
        if (sent_ == pending_.size()) {
            pending_.clear();
            sent_ = 0;
            lastUs_ = nowUs;  // the line idles: no credit builds up
        } else if (sent_ > 65536) {
            pending_.erase(0, sent_);
            sent_ = 0;
        }
        return out;
    }
    size_t pending() const { return pending_.size() - sent_; }
    uint32_t overflows() const { return overflows_; }

  private:
    uint32_t baud_;
    std::string pending_;
    size_t sent_ = 0;
    uint64_t lastUs_ = 0;
    bool started_ = false;
    uint32_t overflows_ = 0;
};

}  // namespace imu::fw::host
