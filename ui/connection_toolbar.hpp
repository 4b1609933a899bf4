#pragma once
// Link type, port (or host:port), baud or auto, connect/disconnect, and the link state.
#include <QToolBar>

#include "vehicle/link_health.hpp"

class QComboBox;
class QLabel;
class QPushButton;
class QTimer;

namespace imu::ui {

class ConnectionToolbar : public QToolBar {
    Q_OBJECT
  public:
    explicit ConnectionToolbar(QWidget* parent = nullptr);
    // "synthetic:100", "serial:/dev/ttyUSB0:921600" ("auto" probes), "tcp:host:port", "udp:port".
    QString spec() const;
    void setSpec(const QString& spec);
    void setState(vehicle::LinkState state, const QString& detail);

  signals:
    void connectRequested(const QString& spec);
    void disconnectRequested();

  private:
    void refreshPorts();
    void typeChanged();
    QComboBox* type_;
    QComboBox* target_;
    QComboBox* baud_;
    QPushButton* connect_;
    QLabel* state_;
    QTimer* portTimer_;
    bool connected_ = false;
};

}  // namespace imu::ui
