#pragma once
// The guided magnetometer calibration (issue 6): Prepare, Collect, Result, Write, Verify. Reads
// the vehicle at ~20 Hz from a QTimer (RAW_IMU while collecting, SCALED_IMU while verifying) and
// writes only on the Write page, through CalibrationWriteback: cancelling before it leaves the
// device untouched.
#include <QWizard>
#include <functional>
#include <memory>
#include <optional>

#include "calibration/cal_json.hpp"
#include "calibration/live_session.hpp"
#include "vehicle/calibration_writeback.hpp"
#include "vehicle/vehicle.hpp"

namespace imu::ui {

class CollectPage;
class ResultPage;
class WritePage;
class VerifyPage;

// What the pages share.
struct CalibrationWizardContext {
    vehicle::Vehicle* vehicle = nullptr;
    // The link to write through; null when there is none (the Write page says so).
    std::function<vehicle::CalibrationTransport*()> transport;
    std::optional<calibration::CalibrationLocation> location;
    std::optional<calibration::ExpectedField> wmm;
    std::array<std::optional<float>, vehicle::kMagCalParamCount> deviceCalibration{};
    calibration::LiveSessionSettings sessionSettings{};
    std::unique_ptr<calibration::LiveCalibrationSession> session;
    std::optional<calibration::MagCalReport> report;
    calibration::MagCalInput reportSamples;  // what `report` was fitted on
    calibration::ScaleBiasSource chosen = calibration::ScaleBiasSource::Paper;
    std::optional<calibration::ScaleBias> imported;  // from Import JSON: written instead
    int pollIntervalMs = 50;
};

class CalibrationWizard : public QWizard {
    Q_OBJECT
  public:
    enum PageId { Prepare, Collect, Result, Write, Verify };

    CalibrationWizard(vehicle::Vehicle& vehicle,
                      std::function<vehicle::CalibrationTransport*()> transport,
                      QWidget* parent = nullptr);
    ~CalibrationWizard() override;

    CalibrationWizardContext& context() { return *ctx_; }
    CollectPage* collectPage() const { return collect_; }
    ResultPage* resultPage() const { return result_; }
    WritePage* writePage() const { return write_; }
    VerifyPage* verifyPage() const { return verify_; }
    void done(int result) override;

  private:
    std::unique_ptr<CalibrationWizardContext> ctx_;
    CollectPage* collect_;
    ResultPage* result_;
    WritePage* write_;
    VerifyPage* verify_;
};

}  // namespace imu::ui
