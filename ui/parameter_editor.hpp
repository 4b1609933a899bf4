#pragma once
// The parameter list: edit a value to write it (verified by the echo), refresh the whole set,
// save to and load from a file (loading writes only the values that differ).
#include <QWidget>
#include <map>

#include "vehicle/vehicle.hpp"

class QTableWidget;
class QLabel;
class QPushButton;

namespace imu::ui {

class ParameterEditor : public QWidget {
    Q_OBJECT
  public:
    explicit ParameterEditor(vehicle::Vehicle& vehicle, QWidget* parent = nullptr);
    void refresh(const vehicle::VehicleSnapshot& s, double now);
    int rowCount() const;
    QString progressText() const;

  private:
    void rebuild(const vehicle::VehicleSnapshot& s);
    void onEdited(int row, int column);
    void saveToFile();
    void loadFromFile();
    void setStatus(const QString& name, const QString& text, const QColor& color);

    vehicle::Vehicle& vehicle_;
    QTableWidget* table_;
    QLabel* progress_;
    QPushButton* refresh_;
    QPushButton* save_;
    QPushButton* load_;
    unsigned long shownVersion_ = ~0ul;
    bool updating_ = false;
    std::map<std::string, int> rows_;
    std::map<std::string, vehicle::ParameterEntry> shown_;
};

}  // namespace imu::ui
