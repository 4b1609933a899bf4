#pragma once
// Export of the replayed log from the GUI: a time range (the whole log, or the replay panel's
// selection), a CSV folder and/or a GPX file, through core's tlog_export. The outcome says what
// was written and what was skipped (damaged bytes, unknown messages, GPS points without a fix).
#include <QDialog>
#include <QString>
#include <memory>

#include "log/tlog_export.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace imu::ui {

struct ExportRequest {
    log::ExportRange range;
    QString csvFolder;  // empty: no CSV
    QString gpxFile;    // empty: no GPX
};

struct ExportOutcome {
    bool ok = false;
    QString summary;  // several lines, for the user
    log::CsvExportReport csv;
    log::GpxExportReport gpx;
};

ExportOutcome exportLog(const log::TlogFile& file, const ExportRequest& request);

class ExportDialog : public QDialog {
    Q_OBJECT
  public:
    ExportDialog(std::shared_ptr<const log::TlogFile> file, const log::ExportRange& initial,
                 QWidget* parent = nullptr);

    ExportRequest request() const;
    void setRequest(const ExportRequest& request);
    // Runs the export now (the Export button does the same) and shows the outcome.
    ExportOutcome exportNow();
    QString resultText() const;

  private:
    void updateButtons();

    std::shared_ptr<const log::TlogFile> file_;
    QDoubleSpinBox* from_;
    QDoubleSpinBox* to_;
    QCheckBox* csvOn_;
    QLineEdit* csvFolder_;
    QCheckBox* gpxOn_;
    QLineEdit* gpxFile_;
    QPushButton* export_;
    QPlainTextEdit* result_;
};

}  // namespace imu::ui
