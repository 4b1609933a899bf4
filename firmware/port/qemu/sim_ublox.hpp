#pragma once
// A u-blox 5 on COM1 for the emulated board: once a second RMC, GGA and GSA for a fixed
// position (Hanoi), paced out at 9600 baud (960 bytes/s) like the real receiver's UART.
#include <cstddef>
#include <cstdint>

#include "hal/uart.hpp"
#include "port/cortexm/ring_buffer.hpp"

namespace imu::fw::qemu {

class SimUblox final : public hal::Uart {
  public:
    static constexpr uint32_t kBytesPerSecond = 960;

    // Advances the receiver to `nowUs`: a new epoch each whole second, bytes released at 9600 baud.
    void advance(uint64_t nowUs) {
        const uint64_t second = nowUs / 1000000u;
        if (second != lastEpoch_) {
            lastEpoch_ = second;
            queueEpoch(static_cast<uint32_t>(second));
        }
        const uint64_t allowed = nowUs * kBytesPerSecond / 1000000u;
        while (released_ < allowed && pendingLength_ > pendingPos_) {
            if (!line_.push(static_cast<uint8_t>(pending_[pendingPos_]))) break;
            ++pendingPos_;
            ++released_;
        }
        if (released_ < allowed && pendingPos_ >= pendingLength_) released_ = allowed;  // idle line
    }

    size_t writeSpace() const override { return 256; }
    size_t write(const uint8_t*, size_t length) override { return length; }  // no UBX config
    size_t read(uint8_t* out, size_t capacity) override { return line_.pop(out, capacity); }

  private:
    void queueEpoch(uint32_t second) {
        pendingLength_ = 0;
        pendingPos_ = 0;
        const uint32_t tod = (6u * 3600u + second) % 86400u;  // starts at 06:00:00 UTC
        char time[10];
        size_t n = 0;
        two(time, n, tod / 3600);
        two(time, n, (tod / 60) % 60);
        two(time, n, tod % 60);
        time[n++] = '.';
        time[n++] = '0';
        time[n++] = '0';
        time[n] = '\0';
        sentence("GPRMC,", time, ",A,2101.7100,N,10551.2520,E,0.012,,130626,,,A");
        sentence("GPGGA,", time, ",2101.7100,N,10551.2520,E,1,08,0.92,12.5,M,-23.1,M,,");
        sentence("GPGSA,A,3,02,05,12,15,18,24,25,29,,,,,1.61,0.92,1.32", "", "");
    }

    static void two(char* s, size_t& n, uint32_t v) {
        s[n++] = static_cast<char>('0' + (v / 10) % 10);
        s[n++] = static_cast<char>('0' + v % 10);
    }

    void put(char c) {
        if (pendingLength_ < sizeof pending_) pending_[pendingLength_++] = c;
    }

    void sentence(const char* a, const char* b, const char* c) {
        uint8_t sum = 0;
        put('$');
        for (const char* parts[3] = {a, b, c}; const char* p : parts)
            for (; *p != '\0'; ++p) {
                sum = static_cast<uint8_t>(sum ^ static_cast<uint8_t>(*p));
                put(*p);
            }
        put('*');
        put("0123456789ABCDEF"[sum >> 4]);
        put("0123456789ABCDEF"[sum & 0xF]);
        put('\r');
        put('\n');
    }

    char pending_[256]{};
    size_t pendingLength_{0};
    size_t pendingPos_{0};
    uint64_t lastEpoch_{~uint64_t{0}};
    uint64_t released_{0};
    cortexm::ByteRing<256> line_;
};

}  // namespace imu::fw::qemu
