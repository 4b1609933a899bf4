#pragma once
// Numbers into STATUSTEXT without printf.
#include <cmath>
#include <cstdint>

#include "drivers/fixed_text.hpp"

namespace imu::fw::app {

// Fixed point with `decimals` digits (at most 6); "nan"/"inf" for non-finite values.
template <size_t N>
FixedText<N>& appendFloat(FixedText<N>& text, float value, int decimals = 3) {
    if (std::isnan(value)) return text.append("nan");
    if (value < 0) {
        text.appendChar('-');
        value = -value;
    }
    if (std::isinf(value) || value > 4.0e9f) return text.append("inf");
    uint32_t scale = 1;
    for (int i = 0; i < decimals && i < 6; ++i) scale *= 10;
    // Whole and fractional parts apart, so single precision carries every digit a float has
    // (a float above 2^24 has no fraction) and the MCU needs no soft double.
    uint32_t whole = static_cast<uint32_t>(value);
    uint32_t fraction = static_cast<uint32_t>((value - static_cast<float>(whole)) * scale + 0.5f);
    if (fraction >= scale) {
        ++whole;
        fraction -= scale;
    }
    text.appendUnsigned(whole);
    if (decimals <= 0) return text;
    text.appendChar('.');
    for (uint32_t div = scale / 10; div > 0; div /= 10) {
        text.appendChar(static_cast<char>('0' + fraction / div));
        fraction %= div;
    }
    return text;
}

}  // namespace imu::fw::app
