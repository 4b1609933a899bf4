#pragma once
// Small views of the calibration wizard: one axis's min/max range with the current value, and
// the coverage of field directions (equal-area cells seen from +z and from -z).
#include <QWidget>
#include <vector>

#include "calibration/sphere_coverage.hpp"

namespace imu::ui {

class AxisRangeBar : public QWidget {
  public:
    explicit AxisRangeBar(const QString& name, QWidget* parent = nullptr);
    // uT; min > max means no data yet. The scale is +-fullScale.
    void setRange(double min, double max, double current, double fullScale);
    QSize sizeHint() const override { return {260, 22}; }

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    QString name_;
    double min_ = 1, max_ = 0, current_ = 0, fullScale_ = 100;
};

class CoverageView : public QWidget {
  public:
    explicit CoverageView(QWidget* parent = nullptr);
    void setCells(const calibration::SphereCells& cells, const std::vector<int>& samplesPerCell);
    QSize sizeHint() const override { return {260, 130}; }

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    struct Cell {
        double x, y, z;
        int samples;
    };
    std::vector<Cell> cells_;
};

}  // namespace imu::ui
