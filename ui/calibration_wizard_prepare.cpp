// Prepare: is a device there, what motion to make, where we are (for the WMM), and the
// calibration the device holds now (kept for restoring).
#include <QDate>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QRadioButton>
#include <QTimer>
#include <QVBoxLayout>

#include "geo/wmm.hpp"
#include "math/units.hpp"
#include "ui/calibration_wizard_pages.hpp"
#include "vehicle/clock.hpp"

namespace imu::ui {

namespace {
constexpr double kFreshS = 2.0;  // RAW_IMU younger than this: the device is there
}  // namespace

PreparePage::PreparePage(CalibrationWizardContext& ctx, QWidget* parent)
    : QWizardPage(parent), ctx_(ctx) {
    setTitle(tr("Prepare"));
    setSubTitle(tr("Calibrate the magnetometer (paper eq. 2, 3: per-axis min/max, S and B)."));
    auto* layout = new QVBoxLayout(this);
    deviceLabel_ = new QLabel(this);
    deviceLabel_->setObjectName(QStringLiteral("deviceLabel"));
    layout->addWidget(deviceLabel_);

    auto* motion = new QLabel(
        tr("<b>The motion:</b> away from steel, magnets and cables, turn the IMU slowly through "
           "several full 360&deg; rounds: flat about its vertical axis, then on its side, then "
           "nose up and nose down, until every direction on the coverage view turns green. "
           "Collection finishes by itself when coverage and fit quality pass."),
        this);
    motion->setWordWrap(true);
    layout->addWidget(motion);

    auto* where = new QGroupBox(tr("Location (for the expected field, WMM)"), this);
    auto* form = new QFormLayout(where);
    fromGps_ = new QRadioButton(tr("From the GPS fix"), where);
    typedIn_ = new QRadioButton(tr("Typed in"), where);
    unknown_ = new QRadioButton(tr("Unknown (no field-strength check)"), where);
    unknown_->setChecked(true);
    form->addRow(fromGps_);
    form->addRow(typedIn_);
    lat_ = new QDoubleSpinBox(where);
    lat_->setRange(-90, 90);
    lat_->setDecimals(5);
    lon_ = new QDoubleSpinBox(where);
    lon_->setRange(-180, 180);
    lon_->setDecimals(5);
    alt_ = new QDoubleSpinBox(where);
    alt_->setRange(-500, 10000);
    form->addRow(tr("Latitude, deg"), lat_);
    form->addRow(tr("Longitude, deg"), lon_);
    form->addRow(tr("Altitude, m"), alt_);
    form->addRow(unknown_);
    wmmLabel_ = new QLabel(where);
    form->addRow(wmmLabel_);
    layout->addWidget(where);

    currentCalLabel_ = new QLabel(this);
    currentCalLabel_->setObjectName(QStringLiteral("currentCalibration"));
    currentCalLabel_->setWordWrap(true);
    layout->addWidget(currentCalLabel_);
    layout->addStretch();

    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &PreparePage::poll);
}

void PreparePage::initializePage() {
    poll();
    timer_->start(ctx_.pollIntervalMs * 4);
}

void PreparePage::poll() {
    const double now = vehicle::monotonicSeconds();
    const vehicle::VehicleSnapshot s = ctx_.vehicle->state().snapshot();
    const bool was = connected_;
    connected_ = s.rawImu.received() && s.rawImu.age(now) < kFreshS;
    deviceLabel_->setText(connected_ ? tr("<b>Device:</b> connected, RAW_IMU arriving.")
                                     : tr("<b>Device:</b> <span style='color:#c03030'>no RAW_IMU "
                                          "from a device: connect one first.</span>"));
    if (s.lastFixAt >= 0) {
        fromGps_->setEnabled(true);
        fromGps_->setText(tr("From the GPS fix (%1, %2)")
                              .arg(s.lastFix.latDeg, 0, 'f', 5)
                              .arg(s.lastFix.lonDeg, 0, 'f', 5));
        // Offer the fix once, when it first appears; the user's choice stands after that.
        if (!fromGps_->property("offered").toBool()) {
            fromGps_->setProperty("offered", true);
            if (unknown_->isChecked()) fromGps_->setChecked(true);
        }
        if (fromGps_->isChecked()) {
            lat_->setValue(s.lastFix.latDeg);
            lon_->setValue(s.lastFix.lonDeg);
            alt_->setValue(s.lastFix.altM);
        }
    } else {
        fromGps_->setEnabled(false);
        fromGps_->setText(tr("From the GPS fix (no fix yet)"));
    }
    QStringList parts;
    for (std::size_t i = 0; i < vehicle::kMagCalParamCount; ++i) {
        const char* name = vehicle::kMagCalParamNames[i];
        const auto it = s.parameters.find(name);
        if (it != s.parameters.end()) {
            ctx_.deviceCalibration[i] = it->second.value;
            parts << QStringLiteral("%1 = %2")
                         .arg(QLatin1String(name))
                         .arg(it->second.value, 0, 'g', 6);
        } else {
            parts << QStringLiteral("%1 = ?").arg(QLatin1String(name));
        }
    }
    currentCalLabel_->setText(tr("<b>Calibration on the device now</b> (kept for restoring): ") +
                              parts.join(QStringLiteral(", ")));
    if (was != connected_) emit completeChanged();
}

bool PreparePage::isComplete() const {
    return connected_;
}

bool PreparePage::validatePage() {
    timer_->stop();
    ctx_.location.reset();
    ctx_.wmm.reset();
    if (unknown_->isChecked()) return true;
    ctx_.location = calibration::CalibrationLocation{lat_->value(), lon_->value(), alt_->value()};
    const QDate d = QDate::currentDate();
    const auto field =
        geo::magneticField(geo::GeodeticPosition{lat_->value(), lon_->value(), alt_->value()},
                           geo::CalendarDate{d.year(), d.month(), d.day()});
    if (field) {
        ctx_.wmm = calibration::ExpectedField{field->totalNt * units::kMicroTeslaPerNanoTesla,
                                              field->inclinationRad};
        wmmLabel_->setText(tr("WMM: F = %1 uT, I = %2 deg")
                               .arg(field->totalNt * units::kMicroTeslaPerNanoTesla, 0, 'f', 1)
                               .arg(units::radToDeg(field->inclinationRad), 0, 'f', 1));
    } else {
        wmmLabel_->setText(tr("WMM unavailable: %1").arg(QString::fromStdString(field.error())));
    }
    return true;
}

}  // namespace imu::ui
