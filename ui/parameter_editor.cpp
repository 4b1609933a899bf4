#include "ui/parameter_editor.hpp"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/param_table.hpp"
#include "protocol/enums.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/param_compare.hpp"
#include "vehicle/param_file.hpp"

namespace imu::ui {
namespace {

enum Column { kName, kValue, kUnit, kRange, kType, kStatus, kColumns };

QString typeName(uint8_t type) {
    using namespace mavlink;
    switch (type) {
        case MAV_PARAM_TYPE_UINT8:
            return QStringLiteral("UINT8");
        case MAV_PARAM_TYPE_INT8:
            return QStringLiteral("INT8");
        case MAV_PARAM_TYPE_UINT16:
            return QStringLiteral("UINT16");
        case MAV_PARAM_TYPE_INT16:
            return QStringLiteral("INT16");
        case MAV_PARAM_TYPE_UINT32:
            return QStringLiteral("UINT32");
        case MAV_PARAM_TYPE_INT32:
            return QStringLiteral("INT32");
        case MAV_PARAM_TYPE_REAL32:
            return QStringLiteral("REAL32");
        default:
            return QStringLiteral("type %1").arg(type);
    }
}

QString valueText(float v, uint8_t type) {
    return type == mavlink::MAV_PARAM_TYPE_REAL32 ? QString::number(double(v), 'g', 7)
                                                  : QString::number(qint64(v));
}

QString number(float v) {
    return QString::number(double(v), 'g', 6);
}

QTableWidgetItem* readOnlyItem(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
}

}  // namespace

ParameterEditor::ParameterEditor(vehicle::Vehicle& vehicle, QWidget* parent)
    : QWidget(parent), vehicle_(vehicle) {
    table_ = new QTableWidget(0, kColumns, this);
    table_->setHorizontalHeaderLabels(
        {tr("Name"), tr("Value"), tr("Unit"), tr("Range"), tr("Type"), tr("Status")});
    table_->horizontalHeader()->setSectionResizeMode(kStatus, QHeaderView::Stretch);
    table_->verticalHeader()->setVisible(false);
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->setAlternatingRowColors(true);
    progress_ = new QLabel(tr("not fetched"), this);
    progress_->setWordWrap(true);
    refresh_ = new QPushButton(tr("Refresh"), this);
    save_ = new QPushButton(tr("Save…"), this);
    load_ = new QPushButton(tr("Load…"), this);
    auto* buttons = new QHBoxLayout();
    buttons->addWidget(refresh_);
    buttons->addWidget(save_);
    buttons->addWidget(load_);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(buttons);
    layout->addWidget(progress_);
    layout->addWidget(table_, 1);

    connect(refresh_, &QPushButton::clicked, this,
            [this] { vehicle_.fetchParameters(vehicle::monotonicSeconds()); });
    connect(save_, &QPushButton::clicked, this, &ParameterEditor::saveToFile);
    connect(load_, &QPushButton::clicked, this, &ParameterEditor::loadFromFile);
    connect(table_, &QTableWidget::cellChanged, this, &ParameterEditor::onEdited);
}

int ParameterEditor::rowCount() const {
    return table_->rowCount();
}
QString ParameterEditor::progressText() const {
    return progress_->text();
}

void ParameterEditor::setStatus(const QString& name, const QString& text, const QColor& color) {
    const auto it = rows_.find(name.toStdString());
    if (it == rows_.end()) return;
    updating_ = true;
    auto* item = new QTableWidgetItem(text);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    item->setForeground(color);
    table_->setItem(it->second, kStatus, item);
    updating_ = false;
}

void ParameterEditor::rebuild(const vehicle::VehicleSnapshot& s) {
    updating_ = true;
    table_->setRowCount(int(s.parameters.size()));
    int row = 0;
    for (const auto& [name, p] : s.parameters) {
        const auto old = shown_.find(name);
        const bool changed = old == shown_.end() || old->second.value != p.value;
        rows_[name] = row;
        auto* n = readOnlyItem(QString::fromStdString(name));
        auto* v = new QTableWidgetItem(valueText(p.value, p.type));
        // What the firmware's table says about it (nothing for a name it does not have).
        const fw::app::ParamDef* def = fw::app::findParamDef(name);
        auto* unit = readOnlyItem(def ? QString::fromUtf8(def->unit) : QString());
        auto* range = readOnlyItem(
            def ? number(def->min) + QStringLiteral(" .. ") + number(def->max) : QString());
        if (def) {
            n->setToolTip(tr("%1 (default %2)")
                              .arg(QString::fromUtf8(def->description), number(def->defaultValue)));
            v->setToolTip(n->toolTip());
        }
        if (changed && !shown_.empty()) v->setBackground(QColor(255, 245, 190));
        table_->setItem(row, kName, n);
        table_->setItem(row, kValue, v);
        table_->setItem(row, kUnit, unit);
        table_->setItem(row, kRange, range);
        table_->setItem(row, kType, readOnlyItem(typeName(p.type)));
        if (!table_->item(row, kStatus)) table_->setItem(row, kStatus, new QTableWidgetItem());
        ++row;
    }
    shown_ = s.parameters;
    table_->resizeColumnToContents(kName);
    table_->resizeColumnToContents(kUnit);
    table_->resizeColumnToContents(kRange);
    updating_ = false;
}

void ParameterEditor::refresh(const vehicle::VehicleSnapshot& s, double) {
    const auto progress = vehicle_.parameterProgress();
    QString text = tr("%1: %2 of %3")
                       .arg(QString::fromLatin1(vehicle::toString(progress.state)))
                       .arg(progress.received)
                       .arg(progress.expected);
    if (progress.state == vehicle::FetchState::Failed)
        text = tr("<b style='color:#c22'>fetch failed:</b> %1")
                   .arg(QString::fromStdString(progress.message));
    if (progress_->text() != text) progress_->setText(text);
    if (s.parametersVersion != shownVersion_ && isVisible()) {
        shownVersion_ = s.parametersVersion;
        rebuild(s);
    }
    for (const auto& o : vehicle_.takeSetOutcomes()) {
        const QString name = QString::fromStdString(o.name);
        if (o.ok)
            setStatus(name, tr("written, verified (%1 tries)").arg(o.attempts),
                      QColor(20, 130, 40));
        else
            setStatus(name, tr("NOT written: %1").arg(QString::fromStdString(o.message)),
                      QColor(200, 30, 30));
    }
}

void ParameterEditor::onEdited(int row, int column) {
    if (updating_ || column != kValue) return;
    const std::string name = table_->item(row, kName)->text().toStdString();
    const auto it = shown_.find(name);
    if (it == shown_.end()) return;
    bool ok = false;
    const float value = table_->item(row, kValue)->text().trimmed().toFloat(&ok);
    if (!ok || !std::isfinite(value)) {
        setStatus(QString::fromStdString(name), tr("not a number: nothing written"), Qt::red);
        return;
    }
    if (const fw::app::ParamDef* def = fw::app::findParamDef(name);
        def && !(value >= def->min && value <= def->max)) {
        setStatus(QString::fromStdString(name),
                  tr("outside the firmware's range %1 .. %2: nothing written")
                      .arg(number(def->min), number(def->max)),
                  Qt::red);
        return;
    }
    vehicle_.setParameter(name, value, it->second.type, vehicle::monotonicSeconds());
    setStatus(QString::fromStdString(name), tr("writing…"), QColor(160, 110, 0));
}

void ParameterEditor::saveToFile() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save parameters"), QString(),
                                                      tr("Parameter files (*.params *.txt)"));
    if (path.isEmpty()) return;
    std::vector<vehicle::ParameterFileEntry> entries;
    for (const auto& [name, p] : shown_) entries.push_back({name, p.value, p.type});
    std::string error;
    if (!vehicle::saveParameterFile(path.toStdString(), entries, error))
        QMessageBox::warning(this, tr("Save parameters"), QString::fromStdString(error));
}

void ParameterEditor::loadFromFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load parameters"), QString(),
                                                      tr("Parameter files (*.params *.txt)"));
    if (path.isEmpty()) return;
    const auto file = vehicle::loadParameterFile(path.toStdString());
    const auto comparison = vehicle::compareParameters(file.entries, shown_);
    for (const auto& d : comparison.differ) {
        vehicle_.setParameter(d.name, d.file, d.type, vehicle::monotonicSeconds());
        setStatus(QString::fromStdString(d.name), tr("writing…"), QColor(160, 110, 0));
    }
    QString summary = tr("%1 values written, %2 unknown names")
                          .arg(comparison.differ.size())
                          .arg(comparison.unknown.size());
    for (const auto& e : file.errors) summary += QLatin1Char('\n') + QString::fromStdString(e);
    QMessageBox::information(this, tr("Load parameters"), summary);
}

}  // namespace imu::ui
