// The drivers against the simulated chips: identity, configuration bytes, scaling, the HMC5883L's
// X-Z-Y order and overflow, missing or failing chips (reported, bounded), QMC5883L detection and
// recovery.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "drivers/adxl345.hpp"
#include "drivers/hmc5883l.hpp"
#include "drivers/itg3205.hpp"
#include "math/units.hpp"
#include "port/host/sim_adxl345.hpp"
#include "port/host/sim_hmc5883l.hpp"
#include "port/host/sim_i2c_bus.hpp"
#include "port/host/sim_itg3205.hpp"

namespace {

using namespace imu::fw;
using drivers::ReadStatus;
namespace units = imu::units;
constexpr double kG = units::kStandardGravity;

struct Board {
    host::SimClock clock;
    host::SimI2cBus bus{&clock};
    host::SimItg3205 itg;
    host::SimAdxl345 adxl;
    host::SimHmc5883l hmc;
    Board() {
        bus.attach(0x68, itg);
        bus.attach(0x53, adxl);
        bus.attach(0x1E, hmc);
    }
};

bool contains(const char* text, const char* part) {
    return std::strstr(text, part) != nullptr;
}

TEST(Itg3205Driver, IdentityAndConfigurationFor100Hz) {
    Board board;
    drivers::Itg3205<float> gyro(board.bus);
    ASSERT_TRUE(gyro.init()) << gyro.health().message.c_str();
    EXPECT_TRUE(gyro.health().present);
    EXPECT_TRUE(gyro.health().configured);
    EXPECT_EQ(board.itg.peek(0x16), 0x1B);  // FS_SEL=3, DLPF 42 Hz
    EXPECT_EQ(board.itg.peek(0x15), 9);     // 1 kHz / 10
    EXPECT_EQ(board.itg.peek(0x3E), 0x01);  // PLL with X gyro reference
    EXPECT_DOUBLE_EQ(board.itg.sampleRateHz(), 100.0);
    EXPECT_TRUE(board.itg.fullScaleCorrect());
    EXPECT_STREQ(gyro.health().message.c_str(), "ITG3205 ok");
}

TEST(Itg3205Driver, ScalesKnownCountsToRadiansPerSecondAndCelsius) {
    Board board;
    drivers::Itg3205<double> gyro(board.bus);
    ASSERT_TRUE(gyro.init());
    board.itg.setRaw(-13200, 1438, -14375, 0);  // 35 deg C; ~100 deg/s; -1000 deg/s; 0
    drivers::GyroSample<double> sample;
    ASSERT_EQ(gyro.read(sample), ReadStatus::Ok);
    EXPECT_EQ(sample.raw[0], 1438);
    EXPECT_EQ(sample.raw[1], -14375);
    EXPECT_EQ(sample.rawTemperature, -13200);
    EXPECT_NEAR(sample.rate.x(), units::degToRad(1438 / 14.375), 1e-12);
    EXPECT_NEAR(sample.rate.y(), units::degToRad(-1000.0), 1e-12);
    EXPECT_DOUBLE_EQ(sample.rate.z(), 0.0);
    EXPECT_DOUBLE_EQ(sample.temperatureC, 35.0);
    board.itg.setTruth({0.5, -0.25, 2.0}, 42.0);
    ASSERT_EQ(gyro.read(sample), ReadStatus::Ok);
    const double lsb = units::degToRad(1 / 14.375);
    EXPECT_NEAR(sample.rate.x(), 0.5, lsb);
    EXPECT_NEAR(sample.rate.y(), -0.25, lsb);
    EXPECT_NEAR(sample.rate.z(), 2.0, lsb);
    EXPECT_NEAR(sample.temperatureC, 42.0, 1.0 / 280);
}

TEST(Itg3205Driver, BadIdentityIsReported) {
    Board board;
    board.itg.poke(0x00, 0x12);
    drivers::Itg3205<float> gyro(board.bus);
    EXPECT_FALSE(gyro.init());
    EXPECT_FALSE(gyro.health().present);
    EXPECT_STREQ(gyro.health().message.c_str(), "ITG3205 bad id 0x12");
}

TEST(Adxl345Driver, IdentityConfigurationAndLittleEndianScaling) {
    Board board;
    drivers::Adxl345<double> accel(board.bus);
    ASSERT_TRUE(accel.init()) << accel.health().message.c_str();
    EXPECT_EQ(board.adxl.peek(0x2C), 0x0A);
    EXPECT_EQ(board.adxl.peek(0x31), 0x0B);
    EXPECT_EQ(board.adxl.peek(0x2D), 0x08);
    board.adxl.setRaw(256, -512, 0x1234);
    EXPECT_EQ(board.adxl.peek(0x32), 0x00);  // little-endian: low byte first
    EXPECT_EQ(board.adxl.peek(0x33), 0x01);
    drivers::AccelSample<double> sample;
    ASSERT_EQ(accel.read(sample), ReadStatus::Ok);
    EXPECT_EQ(sample.raw[0], 256);
    EXPECT_EQ(sample.raw[1], -512);
    EXPECT_EQ(sample.raw[2], 0x1234);
    EXPECT_NEAR(sample.accel.x(), kG, 1e-12);
    EXPECT_NEAR(sample.accel.y(), -2 * kG, 1e-12);
    board.adxl.setTruth({0.0, 0.0, kG * 15.0});  // 15 g fits in +-16 g full resolution
    ASSERT_EQ(accel.read(sample), ReadStatus::Ok);
    EXPECT_NEAR(sample.accel.z(), kG * 15.0, kG / 256);
}

TEST(Hmc5883lDriver, ConfigurationAndXZYOrder) {
    Board board;
    drivers::Hmc5883l<double> mag(board.bus);
    ASSERT_TRUE(mag.init()) << mag.health().message.c_str();
    EXPECT_EQ(board.hmc.peek(0x00), 0x18);
    EXPECT_EQ(board.hmc.peek(0x01), 0x20);
    board.hmc.setRaw(100, 200, 300);  // X, Y, Z
    drivers::MagSample<double> sample;
    ASSERT_EQ(mag.read(sample), ReadStatus::Ok);  // the init's single-measurement trigger
    ASSERT_EQ(mag.read(sample), ReadStatus::Ok);  // the trigger after the first read
    // On the wire: X, then Z, then Y.
    EXPECT_EQ(board.hmc.peek(0x05) << 8 | board.hmc.peek(0x06), 300);
    EXPECT_EQ(sample.raw[0], 100);
    EXPECT_EQ(sample.raw[1], 200);
    EXPECT_EQ(sample.raw[2], 300);
    EXPECT_NEAR(sample.field.x(), 100 * 100.0 / 1090, 1e-12);
    EXPECT_NEAR(sample.field.y(), 200 * 100.0 / 1090, 1e-12);
    EXPECT_NEAR(sample.field.z(), 300 * 100.0 / 1090, 1e-12);
    EXPECT_EQ(board.hmc.peek(0x02), 0x03);  // single measurement done: idle
}

TEST(Hmc5883lDriver, GainChangesTheScaleAndSingleModeTracksTruth) {
    Board board;
    drivers::Hmc5883lConfig config;
    config.gain = 5;  // 390 LSB/Ga
    drivers::Hmc5883l<double> mag(board.bus, config);
    ASSERT_TRUE(mag.init());
    EXPECT_EQ(board.hmc.gain(), 5);
    const imu::quat::Vec3<double> field(38.8, -1.2, 24.1);  // uT, Hanoi-like
    drivers::MagSample<double> sample;
    for (int i = 0; i < 3; ++i) {
        board.hmc.setTruth(field * (1.0 + 0.1 * i));
        ASSERT_EQ(mag.read(sample), ReadStatus::Ok);  // data measured at the previous trigger
    }
    ASSERT_EQ(mag.read(sample), ReadStatus::Ok);
    const double lsb = 100.0 / 390;
    EXPECT_NEAR((sample.field - field * 1.2).norm(), 0.0, lsb);
    EXPECT_NEAR(sample.raw[0], std::lround(38.8 * 1.2 / 100 * 390), 0);
}

TEST(Hmc5883lDriver, OverflowFlagsTheSampleAndCountsIt) {
    Board board;
    drivers::Hmc5883l<double> mag(board.bus);
    ASSERT_TRUE(mag.init());
    drivers::MagSample<double> sample;
    board.hmc.setTruth({400.0, 0.0, 0.0});  // 4 G is beyond the +-1.3 Ga range of GN1
    ASSERT_EQ(mag.read(sample), ReadStatus::Ok);
    EXPECT_EQ(mag.read(sample), ReadStatus::Invalid);
    EXPECT_TRUE(sample.overflow);
    EXPECT_EQ(sample.raw[0], -4096);
    EXPECT_EQ(mag.health().invalidSamples, 1u);
    EXPECT_FALSE(mag.health().healthy);
    EXPECT_STREQ(mag.health().message.c_str(), "HMC5883L overflow");
    board.hmc.setTruth({40.0, 0.0, 0.0});
    EXPECT_EQ(mag.read(sample), ReadStatus::Invalid);  // the overflowed measurement, then clean
    EXPECT_EQ(mag.read(sample), ReadStatus::Ok);
    EXPECT_TRUE(mag.health().healthy);
    EXPECT_EQ(mag.health().invalidSamples, 2u);
}

TEST(Hmc5883lDriver, PointerWrapsToDataRegisters) {
    host::SimHmc5883l chip;
    chip.setRaw(1, 2, 3);
    uint8_t continuous = 0x00;
    chip.write(0x02, &continuous, 1);
    chip.setRaw(1, 2, 3);
    uint8_t bytes[12];
    chip.read(0x03, bytes, sizeof bytes);  // two full data sets, no re-addressing
    EXPECT_EQ(0, std::memcmp(bytes, bytes + 6, 6));
    EXPECT_EQ(bytes[1], 1);
    EXPECT_EQ(bytes[3], 3);  // Z second
    uint8_t id[4];
    chip.read(0x0A, id, sizeof id);
    EXPECT_EQ(id[0], 'H');
    EXPECT_EQ(id[2], '3');
    EXPECT_EQ(id[3], chip.peek(0x00));  // after 0x0C comes 0x00 (CRA)
}

TEST(Hmc5883lDriver, DetectsQmc5883lInsteadOfReadingGarbage) {
    host::SimI2cBus bus;
    host::SimQmc5883l qmc;
    bus.attach(0x0D, qmc);
    drivers::Hmc5883l<float> mag(bus);
    EXPECT_FALSE(mag.init());
    EXPECT_TRUE(mag.qmc5883lDetected());
    EXPECT_STREQ(mag.health().message.c_str(), "QMC5883L found, not supported");
    drivers::MagSample<float> sample;
    EXPECT_EQ(mag.read(sample), ReadStatus::Unavailable);
    EXPECT_EQ(qmc.writeTransfers(), 0u);  // never configured as if it were an HMC5883L
}

TEST(SensorDrivers, MissingChipIsReportedWithBoundedBusTraffic) {
    Board board;
    board.bus.setFault(0x68, host::SimFault::Absent);
    drivers::Itg3205<float> gyro(board.bus);
    EXPECT_FALSE(gyro.init());
    EXPECT_STREQ(gyro.health().message.c_str(), "ITG3205 not found at 0x68");
    const uint32_t sequence = gyro.health().messageSequence;
    drivers::GyroSample<float> sample;
    const uint32_t before = board.bus.transfers();
    for (int i = 0; i < 1000; ++i) EXPECT_NE(gyro.read(sample), ReadStatus::Ok);
    const uint32_t used = board.bus.transfers() - before;
    // Ten seconds at 100 Hz: one init (3 attempts) per second of back-off.
    EXPECT_LE(used, 10u * 3u);
    EXPECT_GE(used, 9u * 3u);
    EXPECT_EQ(gyro.health().messageSequence, sequence);  // the same message is not repeated
    std::printf("missing ITG3205: %u transfers in 1000 reads, %llu us of bus time\n", used,
                static_cast<unsigned long long>(board.clock.micros()));
}

TEST(SensorDrivers, SlowChipTimesOutAndEveryReadIsBounded) {
    Board board;
    drivers::Adxl345<float> accel(board.bus);
    ASSERT_TRUE(accel.init());
    board.bus.setFault(0x53, host::SimFault::Slow, 50000);
    drivers::AccelSample<float> sample;
    for (int i = 0; i < 20; ++i) {
        const uint64_t start = board.clock.micros();
        EXPECT_NE(accel.read(sample), ReadStatus::Ok);
        // Worst case: an init of 7 transfers x 3 attempts, each cut at the 2 ms bus timeout.
        EXPECT_LE(board.clock.micros() - start, 7u * 3u * 2000u);
    }
    EXPECT_TRUE(contains(accel.health().message.c_str(), "ADXL345"));
    EXPECT_GT(accel.health().failedTransfers, 0u);
    EXPECT_FALSE(accel.health().healthy);
}

TEST(SensorDrivers, TransientNackIsRetriedWithoutLosingTheSample) {
    Board board;
    drivers::Adxl345<float> accel(board.bus);
    ASSERT_TRUE(accel.init());
    board.adxl.setRaw(1, 2, 3);
    board.bus.failNext(0x53, 2);
    drivers::AccelSample<float> sample;
    EXPECT_EQ(accel.read(sample), ReadStatus::Ok);
    EXPECT_EQ(sample.raw[2], 3);
    EXPECT_EQ(accel.health().failedTransfers, 0u);
}

TEST(SensorDrivers, RecoversAndReconfiguresAfterTheChipComesBack) {
    Board board;
    drivers::Itg3205<float> gyro(board.bus);
    ASSERT_TRUE(gyro.init());
    drivers::GyroSample<float> sample;
    board.itg.setRaw(0, 10, 20, 30);
    ASSERT_EQ(gyro.read(sample), ReadStatus::Ok);

    board.bus.setFault(0x68, host::SimFault::Absent);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(gyro.read(sample), ReadStatus::Failed);
    EXPECT_STREQ(gyro.health().message.c_str(), "ITG3205 lost, re-init");
    EXPECT_FALSE(gyro.health().configured);
    EXPECT_EQ(gyro.read(sample), ReadStatus::Unavailable);  // the re-init fails
    EXPECT_STREQ(gyro.health().message.c_str(), "ITG3205 not found at 0x68");

    board.itg.reset();  // it comes back after a power glitch, unconfigured
    board.bus.setFault(0x68, host::SimFault::None);
    board.itg.setRaw(0, 10, 20, 30);
    int reads = 0;
    while (gyro.read(sample) != ReadStatus::Ok && reads < 500) ++reads;
    EXPECT_LE(reads, 101);
    EXPECT_TRUE(gyro.health().healthy);
    EXPECT_EQ(gyro.health().reinitCount, 1u);
    EXPECT_STREQ(gyro.health().message.c_str(), "ITG3205 recovered");
    EXPECT_EQ(board.itg.peek(0x16), 0x1B);  // configuration written again
    EXPECT_EQ(sample.raw[2], 30);
}

}  // namespace

namespace {

TEST(Hmc5883lDriver, ContinuousModeUpdatesWithTheTruth) {
    Board board;
    drivers::Hmc5883lConfig config;
    config.singleMeasurement = false;
    drivers::Hmc5883l<double> mag(board.bus, config);
    ASSERT_TRUE(mag.init());
    EXPECT_EQ(board.hmc.peek(0x02), 0x00);
    board.hmc.setTruth({20.0, -10.0, 40.0});
    drivers::MagSample<double> sample;
    ASSERT_EQ(mag.read(sample), ReadStatus::Ok);
    EXPECT_NEAR(sample.field.x(), 20.0, 0.1);
    EXPECT_NEAR(sample.field.y(), -10.0, 0.1);
    EXPECT_NEAR(sample.field.z(), 40.0, 0.1);
    EXPECT_EQ(board.hmc.peek(0x02), 0x00);  // still continuous
}

}  // namespace
