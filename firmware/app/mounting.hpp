#pragma once
// How the GY-85's chips sit on the board: chip axes to body FRD. The board is mounted component
// side up with its X silk arrow forward; the three chips share the silk X/Y/Z (chip Z up), so
// body = (x, -y, -z) for each of them: a level board then reads accel (0, 0, -g) and the three
// sensors share one body frame. The simulated board applies the inverse (chipFromBody).
#include <array>
#include <cstdint>

#include "math/quaternion.hpp"

namespace imu::fw::app {

// body[i] = sign[i] * chip[axis[i]]
struct AxisMapping {
    std::array<uint8_t, 3> axis;
    std::array<int8_t, 3> sign;
};

struct BoardMounting {
    AxisMapping gyro;
    AxisMapping accel;
    AxisMapping mag;
};

inline constexpr BoardMounting kGy85Mounting{
    {{0, 1, 2}, {1, -1, -1}},  // ITG-3205
    {{0, 1, 2}, {1, -1, -1}},  // ADXL345
    {{0, 1, 2}, {1, -1, -1}},  // HMC5883L
};

namespace detail {
inline int16_t negateCount(int16_t c) {
    return c == -32768 ? int16_t(32767) : int16_t(-c);
}
}  // namespace detail

template <typename T>
quat::Vec3<T> bodyFromChip(const AxisMapping& m, const quat::Vec3<T>& chip) {
    quat::Vec3<T> body;
    for (int i = 0; i < 3; ++i) body[i] = T(m.sign[i]) * chip[m.axis[i]];
    return body;
}

// Counts: `overflowCode` (the HMC5883L's -4096) is carried to the body axis unchanged.
inline std::array<int16_t, 3> bodyFromChipCounts(const AxisMapping& m,
                                                 const std::array<int16_t, 3>& chip,
                                                 int32_t overflowCode = 1 << 20) {
    std::array<int16_t, 3> body{};
    for (int i = 0; i < 3; ++i) {
        const int16_t c = chip[m.axis[i]];
        body[i] = (c == overflowCode || m.sign[i] > 0) ? c : detail::negateCount(c);
    }
    return body;
}

inline std::array<int16_t, 3> chipFromBodyCounts(const AxisMapping& m,
                                                 const std::array<int16_t, 3>& body,
                                                 int32_t overflowCode = 1 << 20) {
    std::array<int16_t, 3> chip{};
    for (int i = 0; i < 3; ++i) {
        const int16_t c = body[i];
        chip[m.axis[i]] = (c == overflowCode || m.sign[i] > 0) ? c : detail::negateCount(c);
    }
    return chip;
}

}  // namespace imu::fw::app
