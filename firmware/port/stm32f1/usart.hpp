#pragma once
// USART with interrupt-driven rings: RXNE fills the receive ring, TXE drains the transmit ring
// (TXEIE on only while there is something to send), so write() never waits for the line.
#include <cstddef>
#include <cstdint>

#include "hal/uart.hpp"
#include "port/cortexm/cortexm.hpp"
#include "port/cortexm/ring_buffer.hpp"
#include "port/stm32f1/registers.hpp"

namespace imu::fw::stm32f1 {

template <size_t TxBytes, size_t RxBytes>
class Usart final : public hal::Uart {
  public:
    Usart(uint32_t base, unsigned irq) : base_(base), irq_(irq) {}

    void start(uint32_t pclkHz, uint32_t baud) {
        r(kUsartBrr) = (pclkHz + baud / 2) / baud;  // 16x oversampling: BRR = f / baud
        r(kUsartCr1) = kUsartCr1Ue | kUsartCr1Te | kUsartCr1Re | kUsartCr1Rxneie;
        cortexm::enableIrq(irq_, 0x40);
    }

    size_t writeSpace() const override { return tx_.space(); }
    size_t write(const uint8_t* data, size_t length) override {
        const size_t n = tx_.push(data, length);
        if (n > 0) {
            cortexm::CriticalSection cs;
            r(kUsartCr1) = r(kUsartCr1) | kUsartCr1Txeie;
        }
        return n;
    }
    size_t read(uint8_t* out, size_t capacity) override { return rx_.pop(out, capacity); }

    void onInterrupt() {
        const uint32_t sr = r(kUsartSr);
        if (sr & (kUsartSrRxne | kUsartSrOre)) {
            const uint8_t b = static_cast<uint8_t>(r(kUsartDr));  // SR then DR clears ORE too
            if (sr & kUsartSrOre) ++overruns_;
            if (!rx_.push(b)) ++overruns_;
        }
        if ((sr & kUsartSrTxe) && (r(kUsartCr1) & kUsartCr1Txeie)) {
            uint8_t b;
            if (tx_.pop(b)) {
                r(kUsartDr) = b;
            } else {
                r(kUsartCr1) = r(kUsartCr1) & ~kUsartCr1Txeie;
            }
        }
    }

    uint32_t overruns() const { return overruns_; }

  private:
    volatile uint32_t& r(uint32_t offset) const { return reg(base_ + offset); }

    uint32_t base_;
    unsigned irq_;
    cortexm::ByteRing<TxBytes> tx_;
    cortexm::ByteRing<RxBytes> rx_;
    uint32_t overruns_{0};
};

}  // namespace imu::fw::stm32f1
