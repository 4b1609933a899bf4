// Result: the paper's S/B and the ellipsoid (with its diagonal) side by side, the quality
// figures and the verdict; the user picks which per-axis S/B the firmware gets. The option with
// the lowest predicted heading error among those that pass is preselected, and the page says why.
#include <QButtonGroup>
#include <QHeaderView>
#include <QLabel>
#include <QRadioButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "calibration/scale_bias_choice.hpp"
#include "math/units.hpp"
#include "ui/calibration_wizard_pages.hpp"

namespace imu::ui {

namespace {

QString vec(const Eigen::Vector3d& v, int decimals) {
    return QStringLiteral("%1, %2, %3")
        .arg(v.x(), 0, 'f', decimals)
        .arg(v.y(), 0, 'f', decimals)
        .arg(v.z(), 0, 'f', decimals);
}

QString wmmText(const std::optional<double>& dev) {
    return dev ? QStringLiteral("%1 %").arg(*dev * 100, 0, 'f', 1) : QStringLiteral("no WMM");
}
}  // namespace

ResultPage::ResultPage(CalibrationWizardContext& ctx, QWidget* parent)
    : QWizardPage(parent), ctx_(ctx) {
    setTitle(tr("Result"));
    setSubTitle(tr("The paper's min/max calibration and the ellipsoid fit, side by side."));
    auto* layout = new QVBoxLayout(this);
    verdict_ = new QLabel(this);
    verdict_->setObjectName(QStringLiteral("verdict"));
    verdict_->setWordWrap(true);
    layout->addWidget(verdict_);
    table_ = new QTableWidget(0, 2, this);
    table_->setHorizontalHeaderLabels({tr("Paper (min/max, eq. 2-3)"), tr("Ellipsoid fit")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setWordWrap(false);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 10);
    table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    layout->addWidget(table_);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    layout->addWidget(summary_);
    preselectWhy_ = new QLabel(this);
    preselectWhy_->setObjectName(QStringLiteral("preselectWhy"));
    preselectWhy_->setWordWrap(true);
    layout->addWidget(preselectWhy_);
    choice_ = new QButtonGroup(this);
    const std::pair<calibration::ScaleBiasSource, QString> options[] = {
        {calibration::ScaleBiasSource::Paper,
         tr("Write the paper's S/B (min/max, eq. 2 as printed)")},
        {calibration::ScaleBiasSource::PaperSymmetric,
         tr("Write the paper's S/B with the corrected S_x (symmetric eq. 2)")},
        {calibration::ScaleBiasSource::Diagonal,
         tr("Write the diagonal of the ellipsoid fit (per-axis S/B)")}};
    for (const auto& [source, text] : options) {
        auto* b = new QRadioButton(text, this);
        b->setObjectName(
            QStringLiteral("choice-%1").arg(QLatin1String(calibration::toString(source))));
        baseText_[int(source)] = text;
        choice_->addButton(b, int(source));
        layout->addWidget(b);
    }
    layout->addStretch(1);
    choice_->button(int(calibration::ScaleBiasSource::Paper))->setChecked(true);
}

calibration::ScaleBiasSource ResultPage::selected() const {
    return calibration::ScaleBiasSource(choice_->checkedId());
}

void ResultPage::select(calibration::ScaleBiasSource source) {
    choice_->button(int(source))->setChecked(true);
}

QString ResultPage::preselectionText() const {
    return preselectWhy_->text();
}

void ResultPage::initializePage() {
    table_->setRowCount(0);
    if (!ctx_.report) return;
    const calibration::CalibrationSummary s = calibration::summarize(*ctx_.report);
    auto row = [&](const QString& name, const QString& paper, const QString& fit) {
        const int r = table_->rowCount();
        table_->insertRow(r);
        table_->setVerticalHeaderItem(r, new QTableWidgetItem(name));
        table_->setItem(r, 0, new QTableWidgetItem(paper));
        table_->setItem(r, 1, new QTableWidgetItem(fit));
    };
    row(tr("S (scale)"), vec(s.paper.scale, 4), vec(s.diagonal.scale, 4) + tr(" (diagonal)"));
    row(tr("B (offset), uT"), vec(s.paper.offset, 2),
        vec(s.diagonal.offset, 2) + tr(" (diagonal)"));
    row(tr("S symmetric / ellipsoid centre"), vec(s.paperSymmetric.scale, 4),
        vec(s.ellipsoidOffsetMicroTesla, 2) + tr(" uT"));
    row(tr("Field strength, uT"), QString::number(s.paperQuality.fieldMicroTesla, 'f', 2),
        QString::number(s.ellipsoidQuality.fieldMicroTesla, 'f', 2));
    row(tr("Residual RMS"),
        QStringLiteral("%1 uT (%2 %)")
            .arg(s.paperQuality.residualRmsMicroTesla, 0, 'f', 2)
            .arg(s.paperQuality.residualRmsRelative * 100, 0, 'f', 2),
        QStringLiteral("%1 uT (%2 %)")
            .arg(s.ellipsoidQuality.residualRmsMicroTesla, 0, 'f', 2)
            .arg(s.ellipsoidQuality.residualRmsRelative * 100, 0, 'f', 2));
    row(tr("Field vs WMM"), wmmText(s.paperQuality.fieldDeviation),
        wmmText(s.ellipsoidQuality.fieldDeviation));
    row(tr("Predicted heading error RMS"),
        QStringLiteral("%1 deg").arg(units::radToDeg(s.paperQuality.predictedHeadingErrorRmsRad), 0,
                                     'f', 2),
        QStringLiteral("%1 deg").arg(
            units::radToDeg(s.ellipsoidQuality.predictedHeadingErrorRmsRad), 0, 'f', 2));
    row(tr("Fit status"), s.paperValid ? tr("valid") : tr("invalid"),
        QString::fromStdString(s.ellipsoidStatus));
    const calibration::ScaleBiasChoice choice =
        calibration::chooseByQuality(*ctx_.report, ctx_.sessionSettings.quality);
    row(tr("Heading error as written (per-axis S/B)"),
        QStringLiteral("%1 deg").arg(units::radToDeg(choice.options[0].headingErrorRmsRad), 0, 'f',
                                     2),
        QStringLiteral("%1 deg (diagonal)")
            .arg(units::radToDeg(choice.options[2].headingErrorRmsRad), 0, 'f', 2));
    summary_->setText(tr("Coverage %1 % of %2 cells, sample thickness %3; samples %4 used of %5 "
                         "(%6 spikes, %7 overflow).")
                          .arg(s.coverageFraction * 100, 0, 'f', 0)
                          .arg(s.coverageCells)
                          .arg(s.sampleThickness, 0, 'f', 2)
                          .arg(s.usedSamples)
                          .arg(s.totalSamples)
                          .arg(s.spikeSamples)
                          .arg(s.overflowSamples));
    for (const calibration::ScaleBiasOption& o : choice.options) {
        QAbstractButton* b = choice_->button(int(o.source));
        b->setText(baseText_[int(o.source)] +
                   QStringLiteral(": %1 deg, %2")
                       .arg(units::radToDeg(o.headingErrorRmsRad), 0, 'f', 2)
                       .arg(o.passes ? tr("passes") : tr("does not pass")));
    }
    choice_->button(int(choice.preselected))->setChecked(true);
    preselectWhy_->setText(QString::fromStdString(choice.why));
    verdict_->setText(verdictText());
    table_->setFixedHeight(table_->horizontalHeader()->sizeHint().height() +
                           table_->verticalHeader()->length() + 2 * table_->frameWidth());
    verdict_->setStyleSheet(s.good ? QStringLiteral("color:#207020; font-weight:bold")
                                   : QStringLiteral("color:#b03020; font-weight:bold"));
}

QString ResultPage::verdictText() const {
    if (!ctx_.report) return tr("No result.");
    const auto& r = *ctx_.report;
    QString text = tr("Verdict: %1").arg(QLatin1String(calibration::toString(r.verdict)));
    if (r.issues.empty()) return text + tr(" - every check passed.");
    return text + QStringLiteral(" - ") + QString::fromStdString(r.issues.front().reason) +
           QStringLiteral(" ") + QString::fromStdString(r.issues.front().hint);
}

bool ResultPage::validatePage() {
    ctx_.chosen = calibration::ScaleBiasSource(choice_->checkedId());
    ctx_.imported.reset();
    return true;
}

}  // namespace imu::ui
