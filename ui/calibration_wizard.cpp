#include "ui/calibration_wizard.hpp"

#include "ui/calibration_wizard_pages.hpp"

namespace imu::ui {

CalibrationWizard::CalibrationWizard(vehicle::Vehicle& vehicle,
                                     std::function<vehicle::CalibrationTransport*()> transport,
                                     QWidget* parent)
    : QWizard(parent), ctx_(std::make_unique<CalibrationWizardContext>()) {
    ctx_->vehicle = &vehicle;
    ctx_->transport = std::move(transport);
    setWindowTitle(tr("Calibrate magnetometer"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnLastPage);
    setPage(Prepare, new PreparePage(*ctx_, this));
    collect_ = new CollectPage(*ctx_, this);
    result_ = new ResultPage(*ctx_, this);
    write_ = new WritePage(*ctx_, this);
    verify_ = new VerifyPage(*ctx_, this);
    setPage(Collect, collect_);
    setPage(Result, result_);
    setPage(Write, write_);
    setPage(Verify, verify_);
    resize(900, 760);
    // Cancel while writing restores the previous values; before that nothing was sent.
    connect(this, &QWizard::rejected, this, [this] {
        collect_->stopCollecting();
        write_->cancelWrite();
    });
}

CalibrationWizard::~CalibrationWizard() = default;

}  // namespace imu::ui
