#pragma once
// The pages of CalibrationWizard. Each reads and writes the shared CalibrationWizardContext.
#include <QWizardPage>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ui/calibration_wizard.hpp"

class QButtonGroup;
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

  private:
    void poll();
    void refresh();
    CalibrationWizardContext& ctx_;
    std::array<AxisRangeBar*, 3> bars_{};
    std::array<QCustomPlot*, 3> loci_{};
    CoverageView* coverage_;
    QLabel* coverageLabel_;
    QLabel* hint_;
    QLabel* counts_;
    QLabel* warnings_;
    QProgressBar* progress_;
    QTimer* timer_;
    double lastRawTime_ = -1;
    std::size_t plotted_ = 0;
};

class ResultPage : public QWizardPage {
  public:
    explicit ResultPage(CalibrationWizardContext& ctx, QWidget* parent = nullptr);
    void initializePage() override;
    bool validatePage() override;
    QString verdictText() const;

  private:
    CalibrationWizardContext& ctx_;
    QTableWidget* table_;
    QLabel* summary_;
    QLabel* verdict_;
    QButtonGroup* choice_;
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
    bool exportJson(const QString& path, QString* error = nullptr);
    bool importJson(const QString& path, QString* error = nullptr);

  private:
    void poll();
    void refresh();
    CalibrationWizardContext& ctx_;
    QLabel* chosenLabel_;
    QTableWidget* table_;
    QLabel* outcome_;
    QPushButton* writeButton_;
    QTimer* timer_;
    std::unique_ptr<vehicle::CalibrationWriteback> writeback_;
    std::map<std::string, double> seenParamAt_;
    double seenAckAt_ = -1;
};

class VerifyPage : public QWizardPage {
  public:
    explicit VerifyPage(CalibrationWizardContext& ctx, QWidget* parent = nullptr);
    void initializePage() override;
    void cleanupPage() override;
    bool passed() const { return passed_; }
    bool finishedCheck() const { return finished_; }
    std::size_t samples() const { return norms_.size(); }

  private:
    void poll();
    CalibrationWizardContext& ctx_;
    QLabel* status_;
    QProgressBar* progress_;
    QTimer* timer_;
    std::vector<double> norms_;
    std::vector<double> headings_;
    double lastTime_ = -1;
    bool passed_ = false, finished_ = false;
};

}  // namespace imu::ui
