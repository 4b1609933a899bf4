#pragma once
// Link type (Serial / TCP / UDP), port (serial ports from the hotplug watcher, with descriptions
// and USB ids) or host:port, baud or auto, connect/disconnect, and the link state.
#include <QToolBar>
#include <memory>
#include <vector>

#include "link/serial_ports.hpp"
#include "ui/link_state_view.hpp"

class QAction;
class QComboBox;
class QLabel;
class QPushButton;

namespace imu::link {
class PortWatcher;
}

namespace imu::ui {

class ConnectionToolbar : public QToolBar {
    Q_OBJECT
  public:
    explicit ConnectionToolbar(QWidget* parent = nullptr);
    ~ConnectionToolbar() override;
    // "serial:/dev/ttyUSB0:921600" ("auto" probes), "tcp:host:port", "udp:port".
    QString spec() const;
    void setSpec(const QString& spec);
    // The state label ("● failed: connection refused — retrying", its tooltip the whole reason);
    // connect/disconnect follows (Disconnect while connecting or retrying).
    void setState(const LinkStateView& view);
    QString stateText() const;  // the label's plain text
    // The serial ports shown (after the watcher's last report).
    const std::vector<link::PortInfo>& ports() const { return ports_; }
    // The text of a port in the list: "/dev/ttyUSB0  CP2102 USB to UART [10c4:ea60]".
    static QString portLabel(const link::PortInfo& port);
    // The "Record" toggle (checkable): recording of every live connection on or off.
    QAction* recordAction() const { return record_; }
    // "Forward...": the link settings' forward peers (the window opens the dialog).
    QAction* forwardAction() const { return forward_; }
    void setForwardCount(int peers);
    // A replay is never recorded: the toggle is greyed out and says so.
    void setRecordingAllowed(bool allowed);

  signals:
    void connectRequested(const QString& spec);
    void disconnectRequested();

  private:
    void typeChanged();
    void showPorts(std::vector<link::PortInfo> ports);
    void updateWatcher();

    QComboBox* type_;
    QComboBox* target_;
    QComboBox* baud_;
    QPushButton* connect_;
    QLabel* state_;
    QAction* record_;
    QAction* forward_;
    std::unique_ptr<link::PortWatcher> watcher_;
    std::vector<link::PortInfo> ports_;
    bool connected_ = false;
    LinkStateView shown_;
};

}  // namespace imu::ui
