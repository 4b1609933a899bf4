#pragma once
// STM32F103 peripheral registers used by the port (RM0008), as addresses; no vendor headers.
#include <cstdint>

#include "port/cortexm/cortexm.hpp"

namespace imu::fw::stm32f1 {

using cortexm::reg;

// RCC (RM0008 7.3)
inline constexpr uint32_t kRcc = 0x40021000;
inline constexpr uint32_t kRccCr = kRcc + 0x00, kRccCfgr = kRcc + 0x04, kRccApb1rstr = kRcc + 0x10,
                          kRccApb2enr = kRcc + 0x18, kRccApb1enr = kRcc + 0x1C,
                          kRccCsr = kRcc + 0x24;
inline constexpr uint32_t kRccCrHseOn = 1u << 16, kRccCrHseRdy = 1u << 17, kRccCrPllOn = 1u << 24,
                          kRccCrPllRdy = 1u << 25;
inline constexpr uint32_t kRccCsrLsiOn = 1u << 0, kRccCsrLsiRdy = 1u << 1, kRccCsrRmvf = 1u << 24,
                          kRccCsrIwdgRstf = 1u << 29, kRccCsrWwdgRstf = 1u << 30,
                          kRccCsrPorRstf = 1u << 27, kRccCsrSftRstf = 1u << 28;
inline constexpr uint32_t kApb2Afio = 1u << 0, kApb2GpioA = 1u << 2, kApb2GpioB = 1u << 3,
                          kApb2Usart1 = 1u << 14;
inline constexpr uint32_t kApb1Usart2 = 1u << 17, kApb1I2c1 = 1u << 21;

// FLASH (RM0008 3.3.3, PM0075)
inline constexpr uint32_t kFlash = 0x40022000;
inline constexpr uint32_t kFlashAcr = kFlash + 0x00, kFlashKeyr = kFlash + 0x04,
                          kFlashSr = kFlash + 0x0C, kFlashCr = kFlash + 0x10,
                          kFlashAr = kFlash + 0x14;
inline constexpr uint32_t kFlashSrBsy = 1u << 0, kFlashSrPgErr = 1u << 2,
                          kFlashSrWrPrtErr = 1u << 4, kFlashSrEop = 1u << 5;
inline constexpr uint32_t kFlashCrPg = 1u << 0, kFlashCrPer = 1u << 1, kFlashCrStrt = 1u << 6,
                          kFlashCrLock = 1u << 7;

// GPIO (RM0008 9.2): CRL pins 0-7, CRH pins 8-15, 4 bits each (CNF[1:0] MODE[1:0]).
inline constexpr uint32_t kGpioA = 0x40010800, kGpioB = 0x40010C00;
inline constexpr uint32_t kGpioCrl = 0x00, kGpioCrh = 0x04, kGpioIdr = 0x08, kGpioBsrr = 0x10,
                          kGpioBrr = 0x14;
inline constexpr uint32_t kPinInputFloating = 0x4, kPinOutOpenDrain = 0x7, kPinAfPushPull = 0xB,
                          kPinAfOpenDrain = 0xF;

inline void configurePin(uint32_t port, unsigned pin, uint32_t mode) {
    const uint32_t address = port + (pin < 8 ? kGpioCrl : kGpioCrh);
    const unsigned shift = (pin % 8) * 4;
    reg(address) = (reg(address) & ~(0xFu << shift)) | (mode << shift);
}

// USART (RM0008 27.6)
inline constexpr uint32_t kUsart1 = 0x40013800, kUsart2 = 0x40004400;
inline constexpr uint32_t kUsartSr = 0x00, kUsartDr = 0x04, kUsartBrr = 0x08, kUsartCr1 = 0x0C;
inline constexpr uint32_t kUsartSrOre = 1u << 3, kUsartSrRxne = 1u << 5, kUsartSrTxe = 1u << 7;
inline constexpr uint32_t kUsartCr1Re = 1u << 2, kUsartCr1Te = 1u << 3, kUsartCr1Rxneie = 1u << 5,
                          kUsartCr1Txeie = 1u << 7, kUsartCr1Ue = 1u << 13;

// I2C1 (RM0008 26.6)
inline constexpr uint32_t kI2c1 = 0x40005400;
inline constexpr uint32_t kI2cCr1 = 0x00, kI2cCr2 = 0x04, kI2cDr = 0x10, kI2cSr1 = 0x14,
                          kI2cSr2 = 0x18, kI2cCcr = 0x1C, kI2cTrise = 0x20;
inline constexpr uint32_t kI2cCr1Pe = 1u << 0, kI2cCr1Start = 1u << 8, kI2cCr1Stop = 1u << 9,
                          kI2cCr1Ack = 1u << 10, kI2cCr1Pos = 1u << 11, kI2cCr1Swrst = 1u << 15;
inline constexpr uint32_t kI2cSr1Sb = 1u << 0, kI2cSr1Addr = 1u << 1, kI2cSr1Btf = 1u << 2,
                          kI2cSr1Rxne = 1u << 6, kI2cSr1Txe = 1u << 7, kI2cSr1Berr = 1u << 8,
                          kI2cSr1Arlo = 1u << 9, kI2cSr1Af = 1u << 10;
inline constexpr uint32_t kI2cSr2Busy = 1u << 1;

// IWDG (RM0008 19.4), clocked by the ~40 kHz LSI.
inline constexpr uint32_t kIwdg = 0x40003000;
inline constexpr uint32_t kIwdgKr = kIwdg + 0x00, kIwdgPr = kIwdg + 0x04, kIwdgRlr = kIwdg + 0x08,
                          kIwdgSr = kIwdg + 0x0C;

// Interrupt numbers (RM0008 10.1.2, medium density).
inline constexpr unsigned kIrqUsart1 = 37, kIrqUsart2 = 38;
inline constexpr unsigned kIrqCount = 43;

}  // namespace imu::fw::stm32f1
