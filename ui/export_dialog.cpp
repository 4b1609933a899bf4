#include "ui/export_dialog.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardPaths>

namespace imu::ui {

ExportOutcome exportLog(const log::TlogFile& file, const ExportRequest& request) {
    ExportOutcome out;
    QStringList lines;
    const auto [first, last] = log::recordsInRange(file, request.range);
    lines << QObject::tr("Range: %1 records of %2 (%3 s to %4 s of %5 s)")
                 .arg(last - first)
                 .arg(file.size())
                 .arg(request.range.fromS.value_or(0.0), 0, 'f', 1)
                 .arg(request.range.toS.value_or(file.durationS()), 0, 'f', 1)
                 .arg(file.durationS(), 0, 'f', 1);
    bool ok = true;
    if (request.csvFolder.isEmpty() && request.gpxFile.isEmpty()) {
        lines << QObject::tr("Nothing to export: choose a CSV folder or a GPX file.");
        ok = false;
    }
    if (!request.csvFolder.isEmpty()) {
        out.csv = log::exportCsv(file, request.csvFolder.toStdString(), request.range);
        if (!out.csv.ok()) {
            ok = false;
            lines << QObject::tr("CSV failed: %1").arg(QString::fromStdString(out.csv.error));
        } else {
            QStringList per;
            for (const auto& [name, rows] : out.csv.rowsPerMessage)
                per << QStringLiteral("%1 %2").arg(QString::fromStdString(name)).arg(rows);
            lines << QObject::tr("CSV: %1 files, %2 rows in %3")
                         .arg(out.csv.files.size())
                         .arg(out.csv.rows)
                         .arg(request.csvFolder);
            if (!per.isEmpty()) lines << QStringLiteral("  ") + per.join(QStringLiteral(", "));
            if (out.csv.unknownRecords > 0)
                lines << QObject::tr("  skipped %1 records of messages this build cannot decode")
                             .arg(out.csv.unknownRecords);
        }
    }
    if (!request.gpxFile.isEmpty()) {
        out.gpx = log::exportGpx(file, request.gpxFile.toStdString(), request.range);
        if (!out.gpx.ok()) {
            ok = false;
            lines << QObject::tr("GPX failed: %1").arg(QString::fromStdString(out.gpx.error));
        } else {
            lines << QObject::tr("GPX: %1 track points to %2")
                         .arg(out.gpx.points)
                         .arg(request.gpxFile);
            if (out.gpx.withoutFix > 0)
                lines << QObject::tr("  skipped %1 GPS_RAW_INT without a fix")
                             .arg(out.gpx.withoutFix);
        }
    }
    const log::TlogScanReport& r = file.report();
    lines << (r.clean() ? QObject::tr("Log: no damaged bytes")
                        : QObject::tr("Log: %1 (skipped, not exported)")
                              .arg(QString::fromStdString(r.summary())));
    out.ok = ok;
    out.summary = lines.join(QLatin1Char('\n'));
    return out;
}

ExportDialog::ExportDialog(std::shared_ptr<const log::TlogFile> file,
                           const log::ExportRange& initial, QWidget* parent)
    : QDialog(parent), file_(std::move(file)) {
    setWindowTitle(tr("Export log"));
    const double duration = file_ ? file_->durationS() : 0.0;
    const auto spin = [&](double value) {
        auto* s = new QDoubleSpinBox(this);
        s->setRange(0, duration);
        s->setDecimals(2);
        s->setSuffix(tr(" s"));
        s->setValue(value);
        return s;
    };
    from_ = spin(initial.fromS.value_or(0.0));
    to_ = spin(initial.toS.value_or(duration));

    const QFileInfo log(file_ ? QString::fromStdString(file_->path()) : QString());
    const QString base = log.absolutePath() + QLatin1Char('/') + log.completeBaseName();
    csvOn_ = new QCheckBox(tr("CSV, one file per message, into"), this);
    csvOn_->setChecked(true);
    csvFolder_ = new QLineEdit(base + QStringLiteral("-csv"), this);
    csvFolder_->setMinimumWidth(380);
    auto* csvBrowse = new QPushButton(tr("Browse..."), this);
    gpxOn_ = new QCheckBox(tr("GPX track to"), this);
    gpxOn_->setChecked(true);
    gpxFile_ = new QLineEdit(base + QStringLiteral(".gpx"), this);
    auto* gpxBrowse = new QPushButton(tr("Browse..."), this);
    result_ = new QPlainTextEdit(this);
    result_->setReadOnly(true);
    result_->setMinimumHeight(110);
    result_->setPlaceholderText(tr("What was written and what was skipped appears here."));

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    export_ = buttons->addButton(tr("Export"), QDialogButtonBox::ActionRole);

    const auto row = [this](QWidget* a, QWidget* b) {
        auto* h = new QHBoxLayout;
        h->addWidget(a, 1);
        h->addWidget(b);
        return h;
    };
    auto* range = new QHBoxLayout;
    range->addWidget(from_);
    range->addWidget(new QLabel(tr("to"), this));
    range->addWidget(to_);
    range->addStretch(1);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Log"), new QLabel(log.fileName(), this));
    form->addRow(tr("From"), range);
    form->addRow(csvOn_, row(csvFolder_, csvBrowse));
    form->addRow(gpxOn_, row(gpxFile_, gpxBrowse));
    form->addRow(result_);
    form->addRow(buttons);

    connect(csvBrowse, &QPushButton::clicked, this, [this] {
        const QString d =
            QFileDialog::getExistingDirectory(this, tr("CSV folder"), csvFolder_->text());
        if (!d.isEmpty()) csvFolder_->setText(d);
    });
    connect(gpxBrowse, &QPushButton::clicked, this, [this] {
        const QString f =
            QFileDialog::getSaveFileName(this, tr("GPX file"), gpxFile_->text(), tr("GPX (*.gpx)"));
        if (!f.isEmpty()) gpxFile_->setText(f);
    });
    connect(csvOn_, &QCheckBox::toggled, this, &ExportDialog::updateButtons);
    connect(gpxOn_, &QCheckBox::toggled, this, &ExportDialog::updateButtons);
    connect(export_, &QPushButton::clicked, this, [this] { exportNow(); });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    updateButtons();
}

void ExportDialog::updateButtons() {
    csvFolder_->setEnabled(csvOn_->isChecked());
    gpxFile_->setEnabled(gpxOn_->isChecked());
    export_->setEnabled(file_ && (csvOn_->isChecked() || gpxOn_->isChecked()));
}

ExportRequest ExportDialog::request() const {
    ExportRequest r;
    const double duration = file_ ? file_->durationS() : 0.0;
    // Ends at the log's ends stay open, so no record is lost to rounding.
    if (from_->value() > 0.005) r.range.fromS = from_->value();
    if (to_->value() < duration - 0.005) r.range.toS = to_->value();
    if (csvOn_->isChecked()) r.csvFolder = csvFolder_->text().trimmed();
    if (gpxOn_->isChecked()) r.gpxFile = gpxFile_->text().trimmed();
    return r;
}

void ExportDialog::setRequest(const ExportRequest& r) {
    from_->setValue(r.range.fromS.value_or(0.0));
    to_->setValue(r.range.toS.value_or(to_->maximum()));
    csvOn_->setChecked(!r.csvFolder.isEmpty());
    if (!r.csvFolder.isEmpty()) csvFolder_->setText(r.csvFolder);
    gpxOn_->setChecked(!r.gpxFile.isEmpty());
    if (!r.gpxFile.isEmpty()) gpxFile_->setText(r.gpxFile);
}

ExportOutcome ExportDialog::exportNow() {
    if (!file_) return {};
    if (from_->value() > to_->value()) {
        result_->setPlainText(tr("The range is empty: 'from' is after 'to'."));
        return {};
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const ExportOutcome out = exportLog(*file_, request());
    QApplication::restoreOverrideCursor();
    result_->setPlainText(out.summary);
    return out;
}

QString ExportDialog::resultText() const {
    return result_->toPlainText();
}

}  // namespace imu::ui
