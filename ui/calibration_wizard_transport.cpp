#include "ui/calibration_wizard_transport.hpp"

#include <memory>

#include "ui/calibration_wizard.hpp"
#include "ui/calibration_wizard_pages.hpp"

namespace imu::ui {

void SourceCalibrationTransport::sendParamRead(const std::string& name) {
    if (auto* s = source_ ? source_() : nullptr)
        MavlinkCalibrationTransport(*s).sendParamRead(name);
}

void SourceCalibrationTransport::sendParamSet(const std::string& name, float value) {
    if (auto* s = source_ ? source_() : nullptr)
        MavlinkCalibrationTransport(*s).sendParamSet(name, value);
}

void SourceCalibrationTransport::sendStorageWrite() {
    if (auto* s = source_ ? source_() : nullptr) MavlinkCalibrationTransport(*s).sendStorageWrite();
}

void openCalibrationWizard(QWidget* parent, vehicle::Vehicle& vehicle,
                           SourceCalibrationTransport::SourceFn source) {
    auto* existing = parent->findChild<CalibrationWizard*>(QString(), Qt::FindDirectChildrenOnly);
    if (existing) {
        const auto* wb = existing->writePage()->writeback();
        if (existing->isVisible() || (wb && wb->busy())) {
            existing->show();
            existing->raise();
            return;
        }
        delete existing;
    }
    auto transport = std::make_shared<SourceCalibrationTransport>(std::move(source));
    auto* wizard = new CalibrationWizard(
        vehicle,
        [transport]() -> vehicle::CalibrationTransport* {
            return transport->available() ? transport.get() : nullptr;
        },
        parent);
    wizard->setWindowFlag(Qt::Window);
    wizard->show();
}

}  // namespace imu::ui
