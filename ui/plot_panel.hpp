#pragma once
// One strip chart over named series of the SeriesStore: pause, window length, autoscale, series
// on/off, cursor read-out. refresh() is called at display rate and reads the ring buffers; the
// plot never receives samples one by one.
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
    // Time spent in QCustomPlot's replots (they run queued, after refresh()), for the bench.
    unsigned long replots() const { return replots_; }
    double replotMsTotal() const { return replotMsTotal_; }
    void resetReplotStats() { replots_ = 0, replotMsTotal_ = 0; }

  private:
    void updateReadout(double x);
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
    double windowS_ = 10;
    double cursorX_ = qQNaN();
    int pointsShown_ = 0;
    unsigned long replots_ = 0;
    double replotMsTotal_ = 0;
    std::vector<vehicle::SeriesPoint> scratch_;
};

}  // namespace imu::ui
