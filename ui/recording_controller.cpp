#include "ui/recording_controller.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QTimer>
#include <QWidget>

#include "vehicle/mavlink_telemetry_source.hpp"
#include "vehicle/recording_session.hpp"

namespace imu::ui {

namespace {
log::TlogWriterOptions deferredCreation() {
    log::TlogWriterOptions options;
    options.createOnFirstRecord = true;
    return options;
}
}  // namespace

namespace {

// A free name in `folder`: NAME.tlog, else NAME_2.tlog, NAME_3.tlog...
QString freePath(const QString& folder, const QString& name) {
    const QDir dir(folder);
    QString path = dir.filePath(name);
    const QString stem = QFileInfo(name).completeBaseName();
    for (int i = 2; QFileInfo::exists(path); ++i)
        path = dir.filePath(QStringLiteral("%1_%2.tlog").arg(stem).arg(i));
    return path;
}

}  // namespace

RecordingController::RecordingController(QWidget* window)
    : QObject(window), window_(window), settings_(LogSettings::load()) {
    enabled_ = settings_.recordByDefault;
    poll_ = new QTimer(this);
    poll_->setInterval(500);
    connect(poll_, &QTimer::timeout, this, &RecordingController::poll);
}

RecordingController::~RecordingController() {
    // No signal from here: the window that listens may be half destroyed.
    end();
}

void RecordingController::setSettings(const LogSettings& settings) {
    settings_ = settings;
    settings_.save();
}

void RecordingController::setEnabled(bool on) {
    if (on == enabled_) return;
    enabled_ = on;
    settings_.recordByDefault = on;
    settings_.save();
    if (on)
        begin();
    else
        end();
    poll();
}

void RecordingController::attach(vehicle::MavlinkTelemetrySource* source, const QString& linkSpec) {
    detach();
    source_ = source;
    spec_ = linkSpec;
    begin();
    poll_->start();
    poll();
}

void RecordingController::detach() {
    end();
    source_ = nullptr;
    poll_->stop();
    poll();
}

void RecordingController::begin() {
    if (!source_ || !enabled_ || session_) return;
    error_.clear();
    reported_ = false;
    const QString name = logFileName(settings_.pattern, QDateTime::currentDateTime(), spec_);
    failedPath_ = QDir(settings_.folder).filePath(name);
    if (!QDir().mkpath(settings_.folder)) {
        report(tr("cannot create the log folder %1").arg(settings_.folder));
        return;
    }
    // The file appears with the first frame: a link that never comes up leaves none.
    auto session = std::make_shared<vehicle::RecordingSession>(deferredCreation());
    const QString path = freePath(settings_.folder, name);
    failedPath_ = path;
    if (!session->writer().open(path.toStdString())) {
        report(tr("cannot record to %1: %2")
                   .arg(path, QString::fromStdString(session->writer().lastError())));
        return;
    }
    session_ = session;
    source_->setByteTap(vehicle::RecordingSession::tap(session));
}

void RecordingController::end() {
    if (!session_) return;
    if (source_) source_->setByteTap({});
    // A tap call still running holds its own reference; what it writes after close() is dropped.
    session_->writer().close();
    const auto stats = session_->writer().stats();
    if (stats.writeErrors > 0 && !reported_)
        report(tr("recording %1 failed: %2")
                   .arg(QString::fromStdString(session_->writer().path()),
                        QString::fromStdString(stats.lastError)));
    failedPath_ = QString::fromStdString(session_->writer().path());
    // A link that never came up recorded nothing: no empty file is left behind.
    if (stats.records == 0 && stats.writeErrors == 0 && QFile::remove(failedPath_))
        failedPath_.clear();
    session_.reset();
}

RecordingStatus RecordingController::status() const {
    RecordingStatus s;
    s.error = error_;
    s.path = failedPath_;
    if (session_) {
        const auto w = session_->writer().stats();
        const auto c = session_->recorder().counts();
        s.active = session_->writer().isOpen();
        s.created = session_->writer().created();
        s.path = QString::fromStdString(session_->writer().path());
        s.bytes = w.bytesWritten;
        s.frames = c.framesReceived + c.framesSent;
        s.dropped = w.recordsDropped;
    }
    return s;
}

void RecordingController::poll() {
    if (session_) {
        const auto stats = session_->writer().stats();
        if (stats.writeErrors > 0 && error_.isEmpty())
            report(tr("recording %1 failed: %2")
                       .arg(QString::fromStdString(session_->writer().path()),
                            QString::fromStdString(stats.lastError)));
    }
    emit statusChanged(status());
}

void RecordingController::report(const QString& error) {
    error_ = error;
    if (reported_) return;
    reported_ = true;
    ++messagesShown_;
    // Never modal: the link keeps running, and tests are not blocked.
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Recording"),
                                error + tr("\n\nThe connection keeps running without a log. "
                                           "Choose another folder in File > Log settings."),
                                QMessageBox::Ok, window_);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::NonModal);
    box->show();
}

}  // namespace imu::ui
