#include "port/host/sitl_board.hpp"

#include <fstream>
#include <iterator>

#include "sim/truth_json.hpp"

namespace imu::fw::host {

SitlBoard::SitlBoard(const SitlOptions& options)
    : options_(options),
      com1_(clock_, options.com1Baud),
      com2_(clock_, options.com2Baud, kCom2TxBufferBytes),
      gpsFeed_(options.com1Baud) {
    bus_.attach(drivers::itg3205::kAddress, gyro_);
    bus_.attach(drivers::adxl345::kAddress, accel_);
    bus_.attach(drivers::hmc5883l::kAddress, mag_);
    if (options.failGyro) bus_.setFault(drivers::itg3205::kAddress, SimFault::Absent);
    if (options.failAccel) bus_.setFault(drivers::adxl345::kAddress, SimFault::Absent);
    if (options.failMag) bus_.setFault(drivers::hmc5883l::kAddress, SimFault::Absent);

    hal::Nvm* nvm = nullptr;
    if (!options.storagePath.empty()) {
        fileNvm_ = std::make_unique<FileNvm>(options.storagePath, kNvmBytes);
        if (!fileNvm_->ok()) error_ = "cannot open storage file " + options.storagePath;
        nvm = fileNvm_.get();
    } else {
        ramNvm_ = std::make_unique<RamNvm>(kNvmBytes, false);
        nvm = ramNvm_.get();
    }

    sim::SimConfig config;
    config.durationS = options.durationS > 0 ? options.durationS + 1.0 : 1e7;
    config.gps.rateHz = options.gpsRateHz;
    if (options.gpsNmeaPath.empty()) {
        config.gpsEnabled = true;
        if (options.motion != sim::ProfileKind::Drive) config.gps.outages.clear();
    } else {
        config.gpsEnabled = false;
        std::ifstream in(options.gpsNmeaPath, std::ios::binary);
        if (!in) {
            error_ = "cannot read NMEA file " + options.gpsNmeaPath;
        } else {
            gpsFeed_.push(std::string(std::istreambuf_iterator<char>(in), {}));
        }
    }
    sim_ = std::make_unique<sim::Simulator>(options.motion, config, options.seed);

    app_ = std::make_unique<app::FirmwareApp>(app::FirmwareHal{bus_, com1_, com2_, clock_, *nvm});
}

void SitlBoard::boot() {
    feedSimulation();  // the first sample is there before the drivers look
    app_->boot();
}

bool SitlBoard::finished() const {
    return simDone_ || (options_.durationS > 0 &&
                        clock_.micros() >= static_cast<std::uint64_t>(options_.durationS * 1e6));
}

void SitlBoard::feedSimulation() {
    while (!simDone_ && clock_.micros() >= nextStepUs_) {
        sim::SimStep step;
        if (!sim_->next(step)) {
            simDone_ = true;
            return;
        }
        nextStepUs_ = static_cast<std::uint64_t>((step.index + 1) * 1e6 / sim_->config().rateHz);
        const auto& m = app::kGy85Mounting;
        const auto g = app::chipFromBodyCounts(m.gyro, step.counts.gyro);
        gyro_.setRaw(step.counts.gyroTemperature, g[0], g[1], g[2]);
        const auto a = app::chipFromBodyCounts(m.accel, step.counts.accel);
        accel_.setRaw(a[0], a[1], a[2]);
        if (step.counts.magNew) {
            const auto h =
                app::chipFromBodyCounts(m.mag, step.counts.mag, gy85::hmc5883l::kOverflow);
            mag_.setRaw(h[0], h[1], h[2]);
        }
        if (step.gps && options_.gpsNmeaPath.empty()) gpsFeed_.push(nmea_.epoch(*step.gps), 4096);
        if (!magFailed_ && options_.failMagAtS >= 0 && step.truth.t >= options_.failMagAtS) {
            magFailed_ = true;
            bus_.setFault(drivers::hmc5883l::kAddress, SimFault::Absent);
        }
    }
}

void SitlBoard::runUntil(std::uint64_t untilUs) {
    while (clock_.micros() < untilUs) {
        const std::uint64_t now = clock_.micros();
        const std::uint64_t tick = (now / kTickUs + 1) * kTickUs;
        clock_.set(tick < untilUs ? tick : untilUs);
        feedSimulation();
        const std::string gps = gpsFeed_.release(clock_.micros());
        if (!gps.empty())
            com1_.inject(reinterpret_cast<const std::uint8_t*>(gps.data()), gps.size());
        app_->poll();
    }
}

std::string SitlBoard::truthJson() const {
    return sim::truthJson(*sim_);
}

}  // namespace imu::fw::host
