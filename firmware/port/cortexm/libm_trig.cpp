// newlib's sinf and cosf, replaced in the Cortex-M images by float_trig.hpp's (which says why):
// linked before libm, these keep its exact large-argument reduction out of the image.
#include "port/cortexm/float_trig.hpp"

extern "C" float sinf(float x) {
    return imu::fw::cortexm::sinFloat(x);
}
extern "C" float cosf(float x) {
    return imu::fw::cortexm::cosFloat(x);
}
