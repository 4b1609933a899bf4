#pragma once
// Every message id seen, its rate and count, and its last field values.
#include <QWidget>
#include <map>

#include "vehicle/message_stats.hpp"

class QTreeWidget;
class QTreeWidgetItem;

namespace imu::ui {

class MessageInspector : public QWidget {
    Q_OBJECT
  public:
    explicit MessageInspector(QWidget* parent = nullptr);
    void refresh(const std::vector<vehicle::MessageRecord>& records);
    int messageCount() const { return int(items_.size()); }

  private:
    QTreeWidget* tree_;
    std::map<uint32_t, QTreeWidgetItem*> items_;
};

}  // namespace imu::ui
