#pragma once
// Link settings: the MAVLink forward peers (one udp:HOST:PORT a line). Every frame from the IMU
// goes to each, and what they send goes to the IMU, so QGroundControl, MAVProxy or PlotJuggler
// can attach at the same time. Checked on OK: a malformed line is named and the dialog stays.
#include <QDialog>
#include <QStringList>

class QLabel;
class QPlainTextEdit;

namespace imu::ui {

class ForwardDialog : public QDialog {
    Q_OBJECT
  public:
    ForwardDialog(const QStringList& targets, QWidget* parent = nullptr);
    QStringList targets() const;
    // Empty when every line is a forward target; else what is wrong with the first bad one.
    static QString check(const QStringList& targets);

    void accept() override;

  private:
    QPlainTextEdit* edit_;
    QLabel* error_;
};

}  // namespace imu::ui
