#pragma once
// The simulated board behind imu-sitl: the core simulator's trajectory and GY-85 model drive the
// simulated chips (raw counts, mapped from body axes back into chip axes), a simulated u-blox
// (or a recorded NMEA file) feeds COM1 at 9600 baud, and the real firmware (firmware/app) runs
// on a simulated clock. COM2's bytes leave at the configured baud rate.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/firmware_app.hpp"
#include "port/host/file_nvm.hpp"
#include "port/host/nmea_generator.hpp"
#include "port/host/ram_nvm.hpp"
#include "port/host/sim_adxl345.hpp"
#include "port/host/sim_clock.hpp"
#include "port/host/sim_hmc5883l.hpp"
#include "port/host/sim_i2c_bus.hpp"
#include "port/host/sim_itg3205.hpp"
#include "port/host/sim_uart.hpp"
#include "sim/simulator.hpp"

namespace imu::fw::host {

struct SitlOptions {
    sim::ProfileKind motion = sim::ProfileKind::Static;
    std::uint64_t seed = 1;
    double durationS = 0;     // 0: run until stopped
    std::string storagePath;  // empty: parameters in RAM only
    std::string gpsNmeaPath;  // a recorded NMEA stream instead of the simulated receiver
    std::uint32_t com2Baud = 921600;
    std::uint32_t com1Baud = 9600;
    double gpsRateHz = 1.0;  // 1..5
    bool failGyro = false, failAccel = false, failMag = false;
    double failMagAtS = -1;  // >= 0: the magnetometer disappears at this time
};

class SitlBoard {
  public:
    static constexpr std::size_t kNvmBytes = 4096;
    static constexpr std::size_t kCom2TxBufferBytes = 1024;
    static constexpr std::uint64_t kTickUs = 1000;

    explicit SitlBoard(const SitlOptions& options);

    // Empty when the board is ready, else what went wrong.
    const std::string& error() const { return error_; }

    void boot();
    // Runs the simulated board (and the firmware) until `untilUs` of simulated time.
    void runUntil(std::uint64_t untilUs);
    std::uint64_t nowUs() const { return clock_.micros(); }
    // The end of --duration was reached.
    bool finished() const;

    std::vector<std::uint8_t> takeCom2Output() { return com2_.takeTransmitted(); }
    void com2Input(const std::uint8_t* data, std::size_t length) { com2_.inject(data, length); }

    std::string truthJson() const;
    app::FirmwareApp& firmware() { return *app_; }
    SimI2cBus& bus() { return bus_; }
    const sim::Simulator& simulator() const { return *sim_; }
    std::uint32_t gpsFeedOverflows() const { return gpsFeed_.overflows(); }

  private:
    void feedSimulation();

    SitlOptions options_;
    std::string error_;
    SimClock clock_;
    SimI2cBus bus_{&clock_};
    SimItg3205 gyro_;
    SimAdxl345 accel_;
    SimHmc5883l mag_;
    SimUart com1_;
    SimUart com2_;
    std::unique_ptr<FileNvm> fileNvm_;
    std::unique_ptr<RamNvm> ramNvm_;
    std::unique_ptr<sim::Simulator> sim_;
    NmeaGenerator nmea_;
    PacedFeed gpsFeed_;
    std::unique_ptr<app::FirmwareApp> app_;
    std::uint64_t nextStepUs_ = 0;
    bool simDone_ = false;
    bool magFailed_ = false;
};

}  // namespace imu::fw::host
