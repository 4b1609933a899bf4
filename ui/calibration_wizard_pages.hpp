#pragma once
// The pages of CalibrationWizard. Each reads and writes the shared CalibrationWizardContext.
#include <QWizardPage>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ui/calibration_wizard.hpp"
#include "vehicle/calibration_feed.hpp"
#include "vehicle/mavlink_calibration_transport.hpp"

class QButtonGroup;
class QCPBars;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QTableWidget;
class QTimer;

namespace imu::ui {

class AxisRangeBar;
class CoverageView;

class PreparePage : public QWizardPage {
  public:
    explicit PreparePage(CalibrationWizardContext& ctx, QWidget* parent = nullptr);
    void initializePage() override;
    bool isComplete() const override;
    bool validatePage() override;
    bool connected() const { return connected_; }

  private:
    void poll();
    CalibrationWizardContext& ctx_;
    QLabel* deviceLabel_;
    QLabel* currentCalLabel_;
    QRadioButton* fromGps_;
    QRadioButton* typedIn_;
    QRadioButton* unknown_;
    QDoubleSpinBox* lat_;
    QDoubleSpinBox* lon_;
    QDoubleSpinBox* alt_;
    QLabel* wmmLabel_;
    QTimer* timer_;
    bool connected_ = false;
};

class CollectPage : public QWizardPage {
  public:
    explicit CollectPage(CalibrationWizardContext& ctx, QWidget* parent = nullptr);
    void initializePage() override;
    void cleanupPage() override;
    bool isComplete() const override;
    bool validatePage() override;
    double progress() const;
    void stopCollecting();
    // Samples the tap overwrote before this page read them (0 unless the GUI stalled).
    std::uint64_t lostSamples() const { return feed_.lost(); }
    // RAW_IMU per second of wall time, as they arrive (the session's rate is device time).
    double arrivalRateHz() const { return arrivalRateHz_; }
    bool linkPaused() const;
    QString hintText() const;
    QString countsText() const;
    // Why progress is below 100 (empty at 100), e.g. "insufficient coverage - 40 % ...".
    QString blockerText() const;

  private:
    void poll();
    void refresh();
    QString blockerText(const calibration::LiveStatus& st) const;
    CalibrationWizardContext& ctx_;
    std::array<AxisRangeBar*, 3> bars_{};
    std::array<QCustomPlot*, 3> loci_{};
    CoverageView* coverage_;
    QLabel* coverageLabel_;
    QLabel* hint_;
    QLabel* blocker_;
    QLabel* counts_;
    QLabel* warnings_;
    QProgressBar* progress_;
    QTimer* timer_;
    vehicle::CalibrationFeed feed_;
    double rateWindowStart_ = 0;
    std::size_t rateWindowCount_ = 0;
    double arrivalRateHz_ = 0;
    std::size_t plotted_ = 0;
};

class ResultPage : public QWizardPage {
  public:
    explicit ResultPage(CalibrationWizardContext& ctx, QWidget* parent = nullptr);
    void initializePage() override;
    bool validatePage() override;
    QString verdictText() const;
    // The option checked now (preselected by quality until the user picks another).
    calibration::ScaleBiasSource selected() const;
    void select(calibration::ScaleBiasSource source);
    QString preselectionText() const;

  private:
    CalibrationWizardContext& ctx_;
    QTableWidget* table_;
    QLabel* summary_;
    QLabel* verdict_;
    QLabel* preselectWhy_;
    QButtonGroup* choice_;
    std::map<int, QString> baseText_;
};

class WritePage : public QWizardPage {
  public:
    explicit WritePage(CalibrationWizardContext& ctx, QWidget* parent = nullptr);
    ~WritePage() override;
    void initializePage() override;
    bool isComplete() const override;
    // Starts the write-back of the chosen (or imported) S/B; false when there is no link.
    bool startWrite();
    const vehicle::CalibrationWriteback* writeback() const { return writeback_.get(); }
    // Cancel while writing: the write-back restores the previous values.
    void cancelWrite();
    // Cancel after a verified write (on Verify): the previous values are written back the same
    // verified way. False when there is nothing to restore.
    bool restorePrevious();
    bool restoring() const { return restoring_; }
    bool exportJson(const QString& path, QString* error = nullptr);
    bool importJson(const QString& path, QString* error = nullptr);

  private:
    bool startWriteback(const calibration::ScaleBias& sb);
    void poll();
    void refresh();
    CalibrationWizardContext& ctx_;
    QLabel* chosenLabel_;
    QTableWidget* table_;
    QLabel* outcome_;
    QPushButton* writeButton_;
    QTimer* timer_;
    std::unique_ptr<vehicle::CalibrationWriteback> writeback_;
    vehicle::WritebackFeed feed_;
    bool restoring_ = false;
};

class VerifyPage : public QWizardPage {
  public:
    explicit VerifyPage(CalibrationWizardContext& ctx, QWidget* parent = nullptr);
    void initializePage() override;
    void cleanupPage() override;
    void stopChecking();
    bool passed() const { return passed_; }
    bool finishedCheck() const { return finished_; }
    std::size_t samples() const { return norms_.size(); }
    std::uint64_t lostSamples() const { return lost_; }
    QString statusText() const;

  private:
    void poll();
    void judge();
    void showPlots();
    CalibrationWizardContext& ctx_;
    QLabel* status_;
    QProgressBar* progress_;
    QCustomPlot* normPlot_;
    QCustomPlot* sweepPlot_;
    QCPBars* sweepBars_;
    QTimer* timer_;
    std::vector<double> norms_;
    std::vector<double> headings_;
    std::vector<double> times_;  // device time since the first sample, s
    std::uint64_t cursor_ = 0;
    std::uint64_t lost_ = 0;
    std::vector<vehicle::Received<vehicle::ScaledImuInput>> batch_;
    double lastArrival_ = 0;
    double firstTime_ = 0, lastTime_ = 0;  // device clock of the first and last sample
    bool paused_ = false;
    bool passed_ = false, finished_ = false;
};

}  // namespace imu::ui
