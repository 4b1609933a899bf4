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
}

CalibrationWizard::~CalibrationWizard() = default;

// Cancel before Write sends nothing; while writing, the write-back restores the previous values;
// after a verified write (on Verify) they are written back: cancel never keeps a change, Finish
// does. Here rather than on rejected(): QWizard resets its pages (currentId -1) before that.
void CalibrationWizard::done(int result) {
    if (result == QDialog::Rejected) {
        collect_->stopCollecting();
        verify_->stopChecking();
        write_->cancelWrite();
        if (currentId() == Verify) write_->restorePrevious();
    }
    QWizard::done(result);
}

}  // namespace imu::ui
