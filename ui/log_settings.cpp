#include "ui/log_settings.hpp"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>

namespace imu::ui {
namespace {
const QString kFolderKey = QStringLiteral("logs/folder");
const QString kPatternKey = QStringLiteral("logs/pattern");
const QString kRecordKey = QStringLiteral("logs/recordByDefault");
}  // namespace

QString LogSettings::defaultFolder() {
    return QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation) +
           QStringLiteral("/imustation/logs");
}

QString LogSettings::defaultPattern() {
    return QStringLiteral("imustation-{date}-{time}-{link}.tlog");
}

LogSettings LogSettings::load() {
    QSettings s;
    LogSettings out;
    out.folder = s.value(kFolderKey, defaultFolder()).toString();
    out.pattern = s.value(kPatternKey, defaultPattern()).toString();
    out.recordByDefault = s.value(kRecordKey, true).toBool();
    if (out.folder.trimmed().isEmpty()) out.folder = defaultFolder();
    if (out.pattern.trimmed().isEmpty()) out.pattern = defaultPattern();
    return out;
}

void LogSettings::save() const {
    QSettings s;
    s.setValue(kFolderKey, folder);
    s.setValue(kPatternKey, pattern);
    s.setValue(kRecordKey, recordByDefault);
}

QString logFileName(const QString& pattern, const QDateTime& when, const QString& linkSpec) {
    QString link = linkSpec;
    link.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9.-]+")), QStringLiteral("_"));
    link.remove(QRegularExpression(QStringLiteral("^_+|_+$")));
    QString name = pattern.trimmed().isEmpty() ? LogSettings::defaultPattern() : pattern;
    name.replace(QStringLiteral("{date}"), when.toString(QStringLiteral("yyyyMMdd")));
    name.replace(QStringLiteral("{time}"), when.toString(QStringLiteral("HHmmss")));
    name.replace(QStringLiteral("{link}"), link.isEmpty() ? QStringLiteral("link") : link);
    name.replace(QLatin1Char('/'), QLatin1Char('_'));  // the pattern names a file, not a path
    if (!name.endsWith(QLatin1String(".tlog"))) name += QStringLiteral(".tlog");
    return name;
}

LogSettingsDialog::LogSettingsDialog(const LogSettings& settings, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Log settings"));
    folder_ = new QLineEdit(settings.folder, this);
    folder_->setMinimumWidth(380);
    auto* browse = new QPushButton(tr("Browse..."), this);
    auto* folderRow = new QHBoxLayout;
    folderRow->addWidget(folder_, 1);
    folderRow->addWidget(browse);
    pattern_ = new QLineEdit(settings.pattern, this);
    pattern_->setToolTip(tr("{date} YYYYMMDD, {time} HHMMSS, {link} the connection"));
    record_ = new QCheckBox(tr("Record every connection (replays are never recorded)"), this);
    record_->setChecked(settings.recordByDefault);
    example_ = new QLabel(this);
    example_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* buttons = new QDialogButtonBox(
        QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Folder"), folderRow);
    form->addRow(tr("File name"), pattern_);
    form->addRow(tr("Example"), example_);
    form->addRow(record_);
    form->addRow(buttons);

    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Folder for recordings"), folder_->text());
        if (!dir.isEmpty()) folder_->setText(dir);
    });
    connect(pattern_, &QLineEdit::textChanged, this, &LogSettingsDialog::updateExample);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
            [this] {
                folder_->setText(LogSettings::defaultFolder());
                pattern_->setText(LogSettings::defaultPattern());
                record_->setChecked(true);
            });
    updateExample();
}

void LogSettingsDialog::updateExample() {
    example_->setText(logFileName(pattern_->text(), QDateTime::currentDateTime(),
                                  QStringLiteral("tcp:127.0.0.1:5760")));
}

LogSettings LogSettingsDialog::settings() const {
    LogSettings s;
    s.folder = folder_->text().trimmed().isEmpty() ? LogSettings::defaultFolder()
                                                   : folder_->text().trimmed();
    s.pattern = pattern_->text().trimmed().isEmpty() ? LogSettings::defaultPattern()
                                                     : pattern_->text().trimmed();
    s.recordByDefault = record_->isChecked();
    return s;
}

}  // namespace imu::ui
