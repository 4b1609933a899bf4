#include "ui/calibration_wizard_transport.hpp"

#include <memory>

#include "protocol/text.hpp"
#include "ui/calibration_wizard.hpp"
#include "ui/calibration_wizard_pages.hpp"

namespace imu::ui {

namespace msg = mavlink::msg;

void MavlinkCalibrationTransport::sendParamRead(const std::string& name) {
    msg::ParamRequestRead m;
    m.targetSystem = 0;
    m.targetComponent = 0;
    m.paramIndex = -1;
    m.paramId = mavlink::makeText<16>(name);
    source_.send(m);
}

void MavlinkCalibrationTransport::sendParamSet(const std::string& name, float value) {
    msg::ParamSet m;
    m.targetSystem = 0;
    m.targetComponent = 0;
    m.paramId = mavlink::makeText<16>(name);
    m.paramValue = value;
    m.paramType = mavlink::MAV_PARAM_TYPE_REAL32;
    source_.send(m);
}

void MavlinkCalibrationTransport::sendStorageWrite() {
    msg::CommandLong m;
    m.targetSystem = 0;
    m.targetComponent = 0;
    m.command = mavlink::MAV_CMD_PREFLIGHT_STORAGE;
    m.param1 = 1;
    source_.send(m);
}

}  // namespace imu::ui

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
