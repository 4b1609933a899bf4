#include "ui/sitl_launcher.hpp"

#include <sys/prctl.h>
#include <unistd.h>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QRegularExpression>
#include <csignal>

namespace imu::ui {

SitlLauncher::SitlLauncher(QObject* parent) : QObject(parent), process_(new QProcess(this)) {
    process_->setProcessChannelMode(QProcess::SeparateChannels);
    // The child is told (SIGTERM) when this process ends in any way, a crash or SIGKILL included;
    // without it an ended window leaves imu-sitl streaming, re-parented to init. getppid() closes
    // the race of a parent that died between fork() and prctl(). The death signal follows the
    // thread that forked: start() runs on the GUI thread, which lives as long as the process.
    const pid_t launcher = getpid();
    process_->setChildProcessModifier([launcher] {
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (getppid() != launcher) _exit(1);
    });
    connect(process_, &QProcess::readyReadStandardOutput, this, &SitlLauncher::readOutput);
    connect(process_, &QProcess::readyReadStandardError, this,
            [this] { output_ += process_->readAllStandardError(); });
    connect(process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError) {
        if (reportedFailure_) return;
        reportedFailure_ = true;
        emit failed(tr("imu-sitl: %1").arg(process_->errorString()));
    });
    connect(process_, &QProcess::finished, this, [this](int code, QProcess::ExitStatus) {
        if (!spec_.isEmpty() || reportedFailure_) return;
        reportedFailure_ = true;
        emit failed(tr("imu-sitl exited (code %1) before it listened: %2")
                        .arg(code)
                        .arg(QString::fromLocal8Bit(output_).trimmed()));
    });
}

SitlLauncher::~SitlLauncher() {
    stop();
}

QString SitlLauncher::locate(QString* error) {
    const QString path = QCoreApplication::applicationDirPath() + QStringLiteral("/imu-sitl");
    if (QFileInfo(path).isExecutable()) return path;
    if (error)
        *error =
            tr("imu-sitl not found next to %1 (build it: cmake --build build --target imu-sitl)")
                .arg(QCoreApplication::applicationFilePath());
    return {};
}

bool SitlLauncher::start(const QString& program, const QStringList& extraArgs, QString* error) {
    stop();
    output_.clear();
    spec_.clear();
    reportedFailure_ = false;
    QStringList args{QStringLiteral("--tcp"), QStringLiteral("auto"), QStringLiteral("--no-pty")};
    args += extraArgs;
    process_->start(program, args);
    if (!process_->waitForStarted(5000)) {
        if (error) *error = tr("cannot start %1: %2").arg(program, process_->errorString());
        return false;
    }
    return true;
}

void SitlLauncher::stop() {
    if (process_->state() == QProcess::NotRunning) return;
    process_->terminate();  // SIGTERM: imu-sitl closes its ports and exits
    if (!process_->waitForFinished(2000)) {
        process_->kill();
        process_->waitForFinished(1000);
    }
}

bool SitlLauncher::running() const {
    return process_->state() == QProcess::Running;
}

void SitlLauncher::readOutput() {
    output_ += process_->readAllStandardOutput();
    if (!spec_.isEmpty()) return;
    static const QRegularExpression tcpLine(QStringLiteral("COM2 tcp (\\S+):(\\d+)"));
    const auto m = tcpLine.match(QString::fromLocal8Bit(output_));
    if (!m.hasMatch()) return;
    spec_ = QStringLiteral("tcp:%1:%2").arg(m.captured(1), m.captured(2));
    emit ready(spec_);
}

bool SitlLauncher::waitReady(int timeoutMs) {
    QElapsedTimer t;
    t.start();
    while (spec_.isEmpty() && !reportedFailure_ && t.elapsed() < timeoutMs) {
        process_->waitForReadyRead(50);
        QCoreApplication::processEvents();
    }
    return !spec_.isEmpty();
}

}  // namespace imu::ui
