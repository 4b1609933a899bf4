// Compiled with -fno-exceptions -fno-rtti -DEIGEN_NO_MALLOC: instantiates the portable firmware
// templates the way the bare-metal build will.
#include "drivers/adxl345.hpp"
#include "drivers/hmc5883l.hpp"
#include "drivers/itg3205.hpp"
#include "gps/nmea.hpp"
#include "hal/clock.hpp"
#include "hal/i2c.hpp"
#include "hal/nvm.hpp"
#include "hal/uart.hpp"
#include "storage/param_storage.hpp"

namespace imu::fw {

template class drivers::Itg3205<float>;
template class drivers::Adxl345<float>;
template class drivers::Hmc5883l<float>;

void portabilityCheck(hal::I2cBus& bus, hal::Nvm& nvm, const uint8_t* bytes, size_t length) {
    drivers::Itg3205<float> gyro(bus);
    drivers::Adxl345<float> accel(bus);
    drivers::Hmc5883l<float> mag(bus);
    drivers::GyroSample<float> g;
    drivers::AccelSample<float> a;
    drivers::MagSample<float> m;
    gyro.read(g);
    accel.read(a);
    mag.read(m);
    gps::NmeaParser parser;
    for (size_t i = 0; i < length; ++i) parser.feed(bytes[i], 0);
    storage::ParamStorage store(nvm, 1);
    uint8_t blob[64];
    store.save(blob, sizeof blob);
    store.load(blob, sizeof blob);
}

}  // namespace imu::fw
