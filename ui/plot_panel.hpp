#pragma once
// One strip chart over named series of the SeriesStore: pause, window length,
// autoscale, series on/off, cursor read-out. refresh() is called at display
// rate and reads the ring buffers; the plot never receives samples one by one.
//
// The time axis is relative (0 = now, the window to the left), so it stands
// still while the data scroll: a display frame redraws only the curves' own
// layer, and the axes and grid are drawn again only when a range or a
// series changed (autoscale widens with headroom and narrows only when the data
// use less than half of it).
#include <QWidget>
#include <string>
#include <vector>

#include "vehicle/series_store.hpp"

class QCustomPlot;
class QCheckBox;
class QComboBox;
class QLabel;
class QToolButton;
class QCPItemStraightLine;
class QCPLayer;

namespace imu::ui {

struct PlotSeriesSpec {
    QString label;
    std::string series;  // name in the SeriesStore
    QColor color;
};

class PlotPanel : public QWidget {
    Q_OBJECT
  public:
    // Values are shown as stored value * scale, in `unit`.
    PlotPanel(const vehicle::SeriesStore& store, QString unit, double scale,
              std::vector<PlotSeriesSpec> series, QWidget* parent = nullptr);

    void refresh(double now);
    void setPaused(bool paused);
    void setWindowSeconds(double s);
    int pointsShown() const { return pointsShown_; }
    // Time spent drawing: QCustomPlot's full replots (queued, after refresh())
    // and the curve-layer redraws, for the bench.
    unsigned long replots() const { return replots_; }
    unsigned long fullReplots() const { return fullReplots_; }
    double replotMsTotal() const { return replotMsTotal_; }
    void resetReplotStats() { replots_ = 0, fullReplots_ = 0, replotMsTotal_ = 0; }

  private:
    void updateReadout(double x);
    // New y range for autoscale, or the current one when it still fits the data
    // well.
    bool autoscaleRange(double& lower, double& upper) const;
    const vehicle::SeriesStore& store_;
    QString unit_;
    double scale_;
    std::vector<PlotSeriesSpec> specs_;
    QCustomPlot* plot_;
    QToolButton* pause_;
    QComboBox* window_;
    QCheckBox* autoscale_;
    std::vector<QCheckBox*> enabled_;
    QLabel* readout_;
    QCPItemStraightLine* cursor_ = nullptr;
    QCPLayer* curves_ = nullptr;  // the graphs, buffered on their own
    double windowS_ = 10;
    double cursorAgo_ = qQNaN();  // cursor position, seconds before now (axis coordinate)
    bool fullReplotPending_ = true;
    int pointsShown_ = 0;
    unsigned long replots_ = 0, fullReplots_ = 0;
    double replotMsTotal_ = 0;
    double dataLower_ = 0,
           dataUpper_ = -1;  // value range of the last refresh; empty: lower > upper
    std::vector<vehicle::SeriesPoint> scratch_;
    QString readoutText_;
};

}  // namespace imu::ui
