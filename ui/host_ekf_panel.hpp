#pragma once
// The "Host EKF" dock (issue 7): the firmware's EKF run in the ground station on the raw sensor
// stream (hostekf/host_estimator.hpp), live and in replay. On shows its attitude as the
// translucent second board in the 3D view; the panel shows host roll/pitch/yaw and the angle to
// the firmware's attitude (now, RMS and max over the last 10 s) with a plot of it, and the EKF's
// noise settings as spin boxes that apply at once (in the units of the EKF_* parameters).
#include <QWidget>
#include <array>

#include "hostekf/host_estimator.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace imu::ui {

class AttitudeView3D;
class PlotPanel;

class HostEkfPanel : public QWidget {
    Q_OBJECT
  public:
    // The EKF settings the panel edits, in HostEkfNoise order.
    enum Noise { GyroNoise, AccelNoise, MagNoise, RateWalk, BiasWalk, AccelReject, kNoiseCount };

    HostEkfPanel(vehicle::Vehicle& vehicle, AttitudeView3D* view, QWidget* parent = nullptr);

    // Called from the window's display tick: steps the host EKF over what arrived, then
    // refreshes the read-outs, the plot and the 3D reference (when visible).
    void refresh(double now);

    void setRunning(bool on);
    bool running() const;
    void restartFilter();
    void resetToFirmware();

    hostekf::HostEstimator& estimator() { return host_; }
    const hostekf::HostEstimator& estimator() const { return host_; }
    QDoubleSpinBox* noiseBox(Noise n) const { return noise_[n]; }
    QCheckBox* runBox() const { return run_; }
    QString differenceText() const;
    QString hostText() const;
    PlotPanel* plot() const { return plot_; }

  private:
    void applyNoise();
    void showNoise(const hostekf::HostEkfNoise& n);

    hostekf::HostEstimator host_;
    AttitudeView3D* view_;
    QCheckBox* run_;
    QLabel* roll_;
    QLabel* pitch_;
    QLabel* yaw_;
    QLabel* differenceNow_;
    QLabel* differenceRms_;
    QLabel* differenceMax_;
    QLabel* status_;
    std::array<QDoubleSpinBox*, kNoiseCount> noise_{};
    QPushButton* resetNoise_;
    QPushButton* restart_;
    PlotPanel* plot_;
};

}  // namespace imu::ui
