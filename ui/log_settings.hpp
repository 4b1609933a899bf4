#pragma once
// Where recordings go and how they are named, kept with QSettings ("logs/..."), and the small
// dialog that edits them (File > Log settings...).
#include <QDateTime>
#include <QDialog>
#include <QString>

class QCheckBox;
class QLineEdit;
class QLabel;

namespace imu::ui {

struct LogSettings {
    QString folder;   // created when missing
    QString pattern;  // {date} YYYYMMDD, {time} HHMMSS, {link} the link spec made file-safe
    bool recordByDefault = true;

    static QString defaultFolder();   // Documents/imustation/logs
    static QString defaultPattern();  // imustation-{date}-{time}-{link}.tlog
    static LogSettings load();
    void save() const;
    bool operator==(const LogSettings&) const = default;
};

// "imustation-20240501-140359-tcp_127.0.0.1_5760.tlog" for the default pattern. ".tlog" is
// appended when the pattern does not end with it.
QString logFileName(const QString& pattern, const QDateTime& when, const QString& linkSpec);

class LogSettingsDialog : public QDialog {
    Q_OBJECT
  public:
    explicit LogSettingsDialog(const LogSettings& settings, QWidget* parent = nullptr);
    LogSettings settings() const;

  private:
    void updateExample();

    QLineEdit* folder_;
    QLineEdit* pattern_;
    QCheckBox* record_;
    QLabel* example_;
};

}  // namespace imu::ui
