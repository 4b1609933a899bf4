#pragma once
// `imustation --demo`: runs the firmware's host port (imu-sitl) as a child process, waits for its
// "COM2 tcp HOST:PORT" line (it picks a free port itself with --tcp auto) and reports the link
// spec to connect to. The child is terminated when the launcher goes (with the window), and
// gets SIGTERM from the kernel when this process ends any other way (signal, crash).
#include <QObject>
#include <QProcess>
#include <QStringList>

namespace imu::ui {

class SitlLauncher : public QObject {
    Q_OBJECT
  public:
    explicit SitlLauncher(QObject* parent = nullptr);
    ~SitlLauncher() override;

    // imu-sitl next to the running binary (build/bin/), or empty with `error` set.
    static QString locate(QString* error = nullptr);

    // Starts `program` with --tcp auto --no-pty and `extraArgs` (e.g. --motion tumble).
    bool start(const QString& program, const QStringList& extraArgs, QString* error = nullptr);
    void stop();
    bool running() const;
    // "tcp:127.0.0.1:PORT" once imu-sitl said where it listens, else empty.
    QString spec() const { return spec_; }
    // Blocks (with the event loop running) until ready or the timeout; for tests and --demo.
    bool waitReady(int timeoutMs);
    QString output() const { return QString::fromLocal8Bit(output_); }
    qint64 processId() const { return process_->processId(); }

  signals:
    void ready(const QString& spec);
    void failed(const QString& why);

  private:
    void readOutput();

    QProcess* process_;
    QByteArray output_;
    QString spec_;
    bool reportedFailure_ = false;
};

}  // namespace imu::ui
