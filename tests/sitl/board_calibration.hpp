#pragma once
// Parameters handed to the in-process firmware as the ground station would send them
// (PARAM_SET), and the finished-calibration shortcut: the simulator's true diagonal S/B and the
// declination of its field.
#include <cmath>
#include <cstdint>

#include "math/units.hpp"
#include "port/host/sitl_board.hpp"
#include "protocol/mavlink.hpp"
#include "protocol/msg_param.hpp"

namespace imu::test {

inline void setParam(fw::host::SitlBoard& board, const char* id, float value) {
    mavlink::Encoder gcs(255, 190);
    mavlink::msg::ParamSet p;
    p.paramValue = value;
    p.targetSystem = 1;
    p.targetComponent = 1;
    p.paramId = mavlink::makeText<16>(id);
    p.paramType = 9;  // MAV_PARAM_TYPE_REAL32
    std::uint8_t buf[300];
    const auto n = gcs.encode(p, buf);
    board.firmware().receive(buf, n);
}

inline void applyTrueCalibration(fw::host::SitlBoard& board) {
    const auto& d = board.simulator().sensor().distortion();
    const auto f = board.simulator().sensor().earthFieldNedUt();
    const char* s[3] = {"MAG_SX", "MAG_SY", "MAG_SZ"};
    const char* b[3] = {"MAG_BX", "MAG_BY", "MAG_BZ"};
    for (int i = 0; i < 3; ++i) {
        const double si = 1.0 / d.magSoftIron(i, i);
        setParam(board, s[i], static_cast<float>(si));
        setParam(board, b[i], static_cast<float>(-si * d.magHardIronUt[i]));
    }
    setParam(board, "MAG_DEC", static_cast<float>(units::radToDeg(std::atan2(f[1], f[0]))));
}

}  // namespace imu::test
