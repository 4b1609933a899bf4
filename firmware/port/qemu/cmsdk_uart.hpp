#pragma once
// COM2 on the mps2-an385's CMSDK APB UART0 (0x40004000; RX interrupt 0, TX interrupt 1):
// interrupt-driven rings both ways, so the loop never waits for the line.
#include <cstddef>
#include <cstdint>

#include "hal/uart.hpp"
#include "port/cortexm/cortexm.hpp"
#include "port/cortexm/ring_buffer.hpp"

namespace imu::fw::qemu {

class CmsdkUart final : public hal::Uart {
  public:
    static constexpr uint32_t kData = 0x00, kState = 0x04, kCtrl = 0x08, kIntStatus = 0x0C,
                              kBaudDiv = 0x10;
    static constexpr uint32_t kStateTxFull = 1u << 0, kStateRxFull = 1u << 1;
    static constexpr uint32_t kIntTx = 1u << 0, kIntRx = 1u << 1;

    CmsdkUart(uint32_t base, unsigned rxIrq, unsigned txIrq)
        : base_(base), rxIrq_(rxIrq), txIrq_(txIrq) {}

    void start(uint32_t clockHz, uint32_t baud) {
        r(kBaudDiv) = clockHz / baud;  // QEMU needs >= 16; it does not pace the bytes
        r(kCtrl) = 0x0F;               // TX, RX enabled, TX and RX interrupts
        cortexm::enableIrq(rxIrq_, 0x40);
        cortexm::enableIrq(txIrq_, 0x40);
    }

    size_t writeSpace() const override { return tx_.space(); }
    size_t write(const uint8_t* data, size_t length) override {
        const size_t n = tx_.push(data, length);
        cortexm::CriticalSection cs;
        if (!txBusy_) kick();
        return n;
    }
    size_t read(uint8_t* out, size_t capacity) override {
        {
            cortexm::CriticalSection cs;  // and a byte waiting without an interrupt is not lost
            if (r(kState) & kStateRxFull) onRx();
        }
        return rx_.pop(out, capacity);
    }

    // Clear first, then drain: a byte that lands after the last read raises the interrupt
    // again (clearing after the drain could swallow its interrupt and stall the receiver, which
    // holds one byte and takes no more until it is read).
    void onRx() {
        r(kIntStatus) = kIntRx;
        while (r(kState) & kStateRxFull) {
            if (!rx_.push(static_cast<uint8_t>(r(kData)))) ++rxOverruns_;
        }
    }
    void onTx() {
        r(kIntStatus) = kIntTx;
        kick();
    }

    uint32_t rxOverruns() const { return rxOverruns_; }

  private:
    volatile uint32_t& r(uint32_t offset) const { return cortexm::reg(base_ + offset); }

    void kick() {
        uint8_t b;
        if ((r(kState) & kStateTxFull) == 0 && tx_.pop(b)) {
            txBusy_ = true;
            r(kData) = b;
        } else {
            txBusy_ = (r(kState) & kStateTxFull) != 0;
        }
    }

    uint32_t base_;
    unsigned rxIrq_, txIrq_;
    cortexm::ByteRing<2048> tx_;
    cortexm::ByteRing<512> rx_;
    volatile bool txBusy_{false};
    uint32_t rxOverruns_{0};
};

}  // namespace imu::fw::qemu
