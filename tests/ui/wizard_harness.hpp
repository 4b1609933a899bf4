#pragma once
// What the wizard tests share: imu-sitl started as the demo starts it (ui::SitlLauncher), a
// vehicle with its MAVLink source (optionally through a lossy: link), stepping the wizard
// through its pages, and reading the calibration a device holds or stored.
#include <gtest/gtest.h>

#include <unistd.h>
#include <QDir>
#include <QTest>
#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "qt_app.hpp"
#include "qt_wait.hpp"
#include "ui/calibration_wizard.hpp"
#include "ui/calibration_wizard_pages.hpp"
#include "ui/calibration_wizard_transport.hpp"
#include "ui/screenshot.hpp"
#include "ui/sitl_launcher.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"

#ifndef IMU_SITL_PATH
#define IMU_SITL_PATH ""
#endif

namespace imu::wizard_test {

inline bool sitlBuilt() {
    return !std::string(IMU_SITL_PATH).empty();
}

using MagCal = std::array<float, vehicle::kMagCalParamCount>;

inline void shoot(QWidget* w, const char* page) {
    QTest::qWait(300);  // let the plots replot and the window settle
    const QString dir = QStringLiteral(IMU_TEST_SCREENSHOT_DIR);
    QDir().mkpath(dir);
    const QString path = dir + QStringLiteral("/wizard-%1.png").arg(QLatin1String(page));
    QString error;
    EXPECT_TRUE(ui::saveScreenshot(w, path, &error)) << error.toStdString();
    std::printf("screenshot %s\n", qPrintable(path));
}

inline std::string tempPath(const std::string& name) {
    return QDir::tempPath().toStdString() + "/" + std::to_string(::getpid()) + "_" + name;
}

// The bytes of a file, or nullopt when it does not exist.
inline std::optional<std::string> fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// imu-sitl and a ground-station vehicle connected to it.
class SitlDevice {
  public:
    // `linkPrefix` goes before the launcher's tcp: spec (e.g. "lossy:20:7:").
    bool start(const QStringList& args, const std::string& linkPrefix = {}) {
        qtApp();
        QString qerror;
        if (!sitl_.start(QStringLiteral(IMU_SITL_PATH), args, &qerror)) {
            error_ = qerror.toStdString();
            return false;
        }
        if (!sitl_.waitReady(10000)) {
            error_ = "imu-sitl not ready: " + sitl_.output().toStdString();
            return false;
        }
        source_ = vehicle::MavlinkTelemetrySource::fromSpec(linkPrefix + sitl_.spec().toStdString(),
                                                            vehicle_, error_);
        if (!source_ || !source_->start(error_)) return false;
        transport_ = std::make_unique<ui::MavlinkCalibrationTransport>(*source_);
        return true;
    }
    void stop() {
        if (source_) source_->stop();
        sitl_.stop();
    }
    ~SitlDevice() { stop(); }

    const std::string& error() const { return error_; }
    vehicle::Vehicle& vehicle() { return vehicle_; }
    vehicle::CalibrationTransport* transport() { return transport_.get(); }
    std::function<vehicle::CalibrationTransport*()> transportFn() {
        return [this] { return transport(); };
    }

    // The six MAG_* as the device reports them now (asked again, answers after the request).
    std::optional<MagCal> readCalibration(int timeoutMs = 10000) {
        const double askedAt = vehicle::monotonicSeconds();
        MagCal out{};
        std::array<bool, vehicle::kMagCalParamCount> have{};
        double lastAsk = -1;
        const bool ok = waitUntil(
            [&] {
                const double now = vehicle::monotonicSeconds();
                const auto s = vehicle_.state().snapshot();
                bool all = true;
                for (std::size_t i = 0; i < out.size(); ++i) {
                    const auto it = s.parameters.find(vehicle::kMagCalParamNames[i]);
                    if (it != s.parameters.end() && it->second.updatedAt >= askedAt) {
                        out[i] = it->second.value;
                        have[i] = true;
                    }
                    all = all && have[i];
                }
                if (!all && now - lastAsk > 0.3) {
                    lastAsk = now;
                    for (std::size_t i = 0; i < out.size(); ++i)
                        if (!have[i]) transport_->sendParamRead(vehicle::kMagCalParamNames[i]);
                }
                return all;
            },
            timeoutMs);
        if (!ok) return std::nullopt;
        return out;
    }

  private:
    ui::SitlLauncher sitl_;
    vehicle::Vehicle vehicle_;
    std::unique_ptr<vehicle::MavlinkTelemetrySource> source_;
    std::unique_ptr<ui::MavlinkCalibrationTransport> transport_;
    std::string error_;
};

// What a device stores: imu-sitl started afresh on `storage`, its six MAG_* read.
inline std::optional<MagCal> storedCalibration(const std::string& storage) {
    SitlDevice d;
    if (!d.start({QStringLiteral("--storage"), QString::fromStdString(storage)})) {
        ADD_FAILURE() << d.error();
        return std::nullopt;
    }
    return d.readCalibration();
}

inline MagCal toParams(const Eigen::Vector3d& scale, const Eigen::Vector3d& offset) {
    return {float(scale.x()),  float(scale.y()),  float(scale.z()),
            float(offset.x()), float(offset.y()), float(offset.z())};
}

inline void printParams(const char* what, const MagCal& p) {
    std::printf("%s: S %.6g %.6g %.6g, B %.6g %.6g %.6g uT\n", what, p[0], p[1], p[2], p[3], p[4],
                p[5]);
}

// Prepare: wait for the device and its current calibration, then Next.
inline bool passPrepare(ui::CalibrationWizard& w) {
    auto* prepare = dynamic_cast<ui::PreparePage*>(w.currentPage());
    if (!prepare) return false;
    if (!waitUntil([&] { return prepare->connected(); }, 15000)) return false;
    const bool calRead = waitUntil(
        [&] {
            for (const auto& p : w.context().deviceCalibration)
                if (!p) return false;
            return true;
        },
        15000);
    return calRead;
}

// Collect until 100 % (false on timeout, with the hint printed).
inline bool collectToComplete(ui::CalibrationWizard& w, int timeoutMs) {
    ui::CollectPage* collect = w.collectPage();
    const bool ok = waitUntil([&] { return collect->progress() >= 100; }, timeoutMs);
    const auto st = w.context().session->status();
    std::printf(
        "collect: %zu samples, %.1f Hz arriving (%.1f Hz device), %llu lost, coverage %.0f %%, "
        "progress %.0f, hint '%s'\n",
        st.received, collect->arrivalRateHz(), st.rateHz,
        static_cast<unsigned long long>(collect->lostSamples()), st.coveredFraction * 100,
        st.progress, st.hint.c_str());
    return ok;
}

}  // namespace imu::wizard_test
