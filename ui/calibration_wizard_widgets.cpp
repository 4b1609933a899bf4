#include "ui/calibration_wizard_widgets.hpp"

#include <QPainter>
#include <algorithm>

namespace imu::ui {

AxisRangeBar::AxisRangeBar(const QString& name, QWidget* parent) : QWidget(parent), name_(name) {
    setMinimumHeight(20);
}

void AxisRangeBar::setRange(double min, double max, double current, double fullScale) {
    min_ = min;
    max_ = max;
    current_ = current;
    fullScale_ = std::max(1.0, fullScale);
    update();
}

void AxisRangeBar::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const int labelW = 110;
    const QRectF bar(labelW, 3, width() - labelW - 4, height() - 6);
    auto xOf = [&](double v) {
        const double f = std::clamp((v + fullScale_) / (2 * fullScale_), 0.0, 1.0);
        return bar.left() + f * bar.width();
    };
    p.fillRect(bar, QColor(230, 230, 230));
    p.setPen(QColor(150, 150, 150));
    p.drawLine(QPointF(xOf(0), bar.top()), QPointF(xOf(0), bar.bottom()));
    const bool hasData = min_ <= max_;
    if (hasData) {
        p.fillRect(QRectF(QPointF(xOf(min_), bar.top()), QPointF(xOf(max_), bar.bottom())),
                   QColor(90, 150, 220));
        p.setPen(QPen(QColor(200, 40, 40), 2));
        p.drawLine(QPointF(xOf(current_), bar.top() - 2), QPointF(xOf(current_), bar.bottom() + 2));
    }
    p.setPen(palette().color(QPalette::WindowText));
    const QString text =
        hasData ? QStringLiteral("%1 %2..%3").arg(name_).arg(min_, 0, 'f', 0).arg(max_, 0, 'f', 0)
                : name_ + QStringLiteral(" -");
    p.drawText(QRectF(0, 0, labelW - 4, height()), Qt::AlignVCenter | Qt::AlignLeft, text);
}

CoverageView::CoverageView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(220, 110);
}

void CoverageView::setCells(const calibration::SphereCells& cells,
                            const std::vector<int>& samplesPerCell) {
    cells_.clear();
    for (int i = 0; i < cells.cellCount(); ++i) {
        const Eigen::Vector3d c = cells.cellCenter(i);
        const int n = i < int(samplesPerCell.size()) ? samplesPerCell[std::size_t(i)] : 0;
        cells_.push_back({c.x(), c.y(), c.z(), n});
    }
    update();
}

void CoverageView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const double r = std::min(width() / 4.0, height() / 2.0 - 10) - 4;
    const QPointF centres[2] = {{width() * 0.25, height() / 2.0 + 6},
                                {width() * 0.75, height() / 2.0 + 6}};
    const QString titles[2] = {tr("field up (-z)"), tr("field down (+z)")};
    for (int h = 0; h < 2; ++h) {
        p.setPen(QColor(120, 120, 120));
        p.setBrush(QColor(245, 245, 245));
        p.drawEllipse(centres[h], r, r);
        p.drawText(QRectF(centres[h].x() - r - 10, 0, 2 * r + 20, 14), Qt::AlignCenter, titles[h]);
    }
    const double dot = std::max(3.0, r / 9);
    for (const Cell& c : cells_) {
        const int h = c.z < 0 ? 0 : 1;
        // Seen from outside along z: x up the page (forward), y to the right.
        const QPointF at(centres[h].x() + c.y * r, centres[h].y() - c.x * r);
        p.setPen(Qt::NoPen);
        p.setBrush(c.samples > 0 ? QColor(40, 170, 70) : QColor(210, 70, 60));
        p.drawEllipse(at, dot, dot);
    }
}

}  // namespace imu::ui
