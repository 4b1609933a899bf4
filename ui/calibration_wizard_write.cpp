// Write: the verified write-back (PARAM_SET with echo, storage write, read-back, restore on
// failure) fed from the vehicle's parameters and COMMAND_ACK, polled like the other pages.
#include <QDate>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "ui/calibration_wizard_pages.hpp"
#include "vehicle/clock.hpp"

namespace imu::ui {

WritePage::WritePage(CalibrationWizardContext& ctx, QWidget* parent)
    : QWizardPage(parent), ctx_(ctx) {
    setTitle(tr("Write"));
    setSubTitle(
        tr("Each parameter is set, confirmed by its echo, stored and read back; on any "
           "failure the previous values go back."));
    auto* layout = new QVBoxLayout(this);
    chosenLabel_ = new QLabel(this);
    chosenLabel_->setWordWrap(true);
    layout->addWidget(chosenLabel_);
    table_ = new QTableWidget(int(vehicle::kMagCalParamCount), 4, this);
    table_->setHorizontalHeaderLabels({tr("Previous"), tr("Requested"), tr("Device"), tr("Holds")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    for (std::size_t i = 0; i < vehicle::kMagCalParamCount; ++i)
        table_->setVerticalHeaderItem(
            int(i), new QTableWidgetItem(QLatin1String(vehicle::kMagCalParamNames[i])));
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 10);
    table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->setFixedHeight(table_->horizontalHeader()->sizeHint().height() +
                           table_->verticalHeader()->length() + 2 * table_->frameWidth());
    layout->addWidget(table_);
    outcome_ = new QLabel(this);
    outcome_->setObjectName(QStringLiteral("outcome"));
    outcome_->setWordWrap(true);
    layout->addWidget(outcome_);
    auto* buttons = new QHBoxLayout;
    writeButton_ = new QPushButton(tr("Write to device"), this);
    auto* exportButton = new QPushButton(tr("Export JSON..."), this);
    auto* importButton = new QPushButton(tr("Import JSON..."), this);
    buttons->addWidget(writeButton_);
    buttons->addStretch();
    buttons->addWidget(exportButton);
    buttons->addWidget(importButton);
    layout->addLayout(buttons);
    layout->addStretch(1);
    connect(writeButton_, &QPushButton::clicked, this, [this] { startWrite(); });
    connect(exportButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export calibration"), QString(),
                                                          tr("JSON (*.json)"));
        QString error;
        if (!path.isEmpty() && !exportJson(path, &error)) outcome_->setText(error);
    });
    connect(importButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Import calibration"), QString(),
                                                          tr("JSON (*.json)"));
        QString error;
        if (!path.isEmpty() && !importJson(path, &error)) outcome_->setText(error);
    });
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &WritePage::poll);
}

WritePage::~WritePage() = default;

namespace {
calibration::ScaleBias chosenScaleBias(const CalibrationWizardContext& ctx) {
    if (ctx.imported) return *ctx.imported;
    if (ctx.report) return calibration::chooseScaleBias(*ctx.report, ctx.chosen);
    return {};
}
}  // namespace

void WritePage::initializePage() {
    const calibration::ScaleBias sb = chosenScaleBias(ctx_);
    chosenLabel_->setText(tr("To write (%1): S = %2, %3, %4; B = %5, %6, %7 uT")
                              .arg(ctx_.imported
                                       ? tr("imported file")
                                       : QLatin1String(calibration::toString(ctx_.chosen)))
                              .arg(sb.scale.x(), 0, 'f', 4)
                              .arg(sb.scale.y(), 0, 'f', 4)
                              .arg(sb.scale.z(), 0, 'f', 4)
                              .arg(sb.offset.x(), 0, 'f', 2)
                              .arg(sb.offset.y(), 0, 'f', 2)
                              .arg(sb.offset.z(), 0, 'f', 2));
    refresh();
}

bool WritePage::startWrite() {
    restoring_ = false;
    const calibration::ScaleBias sb = chosenScaleBias(ctx_);
    return startWriteback(sb);
}

bool WritePage::startWriteback(const calibration::ScaleBias& sb) {
    vehicle::CalibrationTransport* transport = ctx_.transport ? ctx_.transport() : nullptr;
    if (!transport) {
        outcome_->setText(tr("No link to a device: nothing was written."));
        return false;
    }
    if (writeback_ && writeback_->busy()) return false;
    writeback_ = std::make_unique<vehicle::CalibrationWriteback>(*transport);
    // Answers already in the vehicle state are older than this attempt: skip them.
    feed_.skipCurrent(ctx_.vehicle->state().snapshot());
    writeback_->start(sb, vehicle::monotonicSeconds());
    writeButton_->setEnabled(false);
    timer_->start(ctx_.pollIntervalMs);
    refresh();
    emit completeChanged();
    return true;
}

bool WritePage::restorePrevious() {
    if (!writeback_ || writeback_->busy()) return false;
    const vehicle::WritebackOutcome& o = writeback_->outcome();
    if (o.state != vehicle::DeviceCalibrationState::NewStored) return false;
    calibration::ScaleBias previous;
    for (std::size_t i = 0; i < vehicle::kMagCalParamCount; ++i) {
        if (!o.params[i].previousKnown) return false;
        (i < 3 ? previous.scale[int(i)] : previous.offset[int(i) - 3]) = o.params[i].previous;
    }
    restoring_ = true;
    return startWriteback(previous);
}

void WritePage::cancelWrite() {
    if (writeback_ && writeback_->busy()) writeback_->cancel(vehicle::monotonicSeconds());
}

void WritePage::poll() {
    if (!writeback_) return;
    feed_.feed(ctx_.vehicle->state().snapshot(), *writeback_);
    writeback_->tick(vehicle::monotonicSeconds());
    refresh();
    if (!writeback_->busy()) {
        timer_->stop();
        writeButton_->setEnabled(true);
        emit completeChanged();
    }
}

void WritePage::refresh() {
    if (!writeback_) {
        for (std::size_t i = 0; i < vehicle::kMagCalParamCount; ++i) {
            const auto& prev = ctx_.deviceCalibration[i];
            table_->setItem(
                int(i), 0,
                new QTableWidgetItem(prev ? QString::number(*prev, 'g', 6) : QStringLiteral("?")));
        }
        return;
    }
    const vehicle::WritebackOutcome& o = writeback_->outcome();
    for (std::size_t i = 0; i < vehicle::kMagCalParamCount; ++i) {
        const vehicle::WritebackParam& p = o.params[i];
        table_->setItem(int(i), 0,
                        new QTableWidgetItem(p.previousKnown ? QString::number(p.previous, 'g', 6)
                                                             : QStringLiteral("?")));
        table_->setItem(int(i), 1, new QTableWidgetItem(QString::number(p.requested, 'g', 6)));
        table_->setItem(int(i), 2,
                        new QTableWidgetItem(p.device ? QString::number(*p.device, 'g', 6)
                                                      : QStringLiteral("-")));
        table_->setItem(int(i), 3, new QTableWidgetItem(QLatin1String(vehicle::toString(p.holds))));
    }
    const QString prefix = restoring_ ? tr("Cancelled after the write, putting the previous "
                                           "calibration back: ")
                                      : QString();
    outcome_->setText(
        prefix + (o.finished ? QString::fromStdString(o.message)
                             : tr("Working: %1").arg(QLatin1String(vehicle::toString(o.phase)))));
    outcome_->setStyleSheet(o.finished
                                ? (o.success ? QStringLiteral("color:#207020; font-weight:bold")
                                             : QStringLiteral("color:#b03020; font-weight:bold"))
                                : QString());
}

bool WritePage::isComplete() const {
    return !writeback_ || !writeback_->busy();
}

bool WritePage::exportJson(const QString& path, QString* error) {
    if (!ctx_.report) {
        if (error) *error = tr("Nothing to export: no calibration was collected.");
        return false;
    }
    calibration::CalibrationFile file =
        calibration::makeCalibrationFile(*ctx_.report, ctx_.reportSamples, ctx_.chosen);
    file.location = ctx_.location;
    file.wmm = ctx_.wmm;
    file.date = QDate::currentDate().toString(Qt::ISODate).toStdString();
    std::string why;
    if (!calibration::writeCalibrationJsonFile(file, path.toStdString(), &why)) {
        if (error) *error = QString::fromStdString(why);
        return false;
    }
    outcome_->setText(tr("Exported to %1").arg(path));
    return true;
}

bool WritePage::importJson(const QString& path, QString* error) {
    const auto file = calibration::readCalibrationJsonFile(path.toStdString());
    if (!file) {
        if (error) *error = QString::fromStdString(file.error());
        return false;
    }
    ctx_.imported = file->chosen;
    initializePage();
    outcome_->setText(tr("Imported %1 (verdict %2): press Write to send it.")
                          .arg(path, QString::fromStdString(file->result.verdict)));
    return true;
}

}  // namespace imu::ui
