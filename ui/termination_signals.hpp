#pragma once
// SIGTERM, SIGINT and SIGHUP (a `kill`, Ctrl+C, a logout) turned into a Qt signal on the GUI
// thread, so the window ends as when it is closed: the link stopped, the recording closed, the
// demo's child terminated. The handler only writes the signal number into a pipe (all a signal
// handler may do); a QSocketNotifier reads it in the event loop.
#include <QObject>

class QSocketNotifier;

namespace imu::ui {

class TerminationSignals : public QObject {
    Q_OBJECT
  public:
    // Installs the handlers; only one instance may exist at a time.
    explicit TerminationSignals(QObject* parent = nullptr);
    // Restores the default actions.
    ~TerminationSignals() override;

    bool installed() const { return notifier_ != nullptr; }

  signals:
    void received(int signalNumber);

  private:
    void drain();

    QSocketNotifier* notifier_ = nullptr;
};

}  // namespace imu::ui
