#include "ui/message_inspector.hpp"

#include <QHeaderView>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace imu::ui {

MessageInspector::MessageInspector(QWidget* parent) : QWidget(parent) {
    tree_ = new QTreeWidget(this);
    tree_->setColumnCount(4);
    tree_->setHeaderLabels({tr("Message / field"), tr("Id"), tr("Rate (Hz)"), tr("Count / value")});
    tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    tree_->setUniformRowHeights(true);
    tree_->setAlternatingRowColors(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(tree_);
}

void MessageInspector::refresh(const std::vector<vehicle::MessageRecord>& records) {
    if (!isVisible() && !items_.empty()) return;
    for (const auto& r : records) {
        QTreeWidgetItem*& item = items_[r.id];
        if (!item) {
            item = new QTreeWidgetItem();
            item->setText(0, QString::fromStdString(r.name));
            item->setText(1, QString::number(r.id));
            item->setTextAlignment(1, Qt::AlignRight);
            item->setTextAlignment(2, Qt::AlignRight);
            // Keep the list ordered by id.
            int at = 0;
            while (at < tree_->topLevelItemCount() &&
                   tree_->topLevelItem(at)->text(1).toUInt() < r.id)
                ++at;
            tree_->insertTopLevelItem(at, item);
        }
        item->setText(2, QString::number(r.rateHz, 'f', 1));
        item->setText(3, QString::number(r.count));
        while (item->childCount() < int(r.fields.size())) item->addChild(new QTreeWidgetItem());
        for (int i = 0; i < int(r.fields.size()); ++i) {
            QTreeWidgetItem* child = item->child(i);
            child->setText(0, QString::fromLatin1(r.fields[i].name));
            child->setText(3, QString::number(r.fields[i].value, 'g', 7));
        }
    }
}

}  // namespace imu::ui
