#include "ui/live_label.hpp"

#include <QApplication>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QHelpEvent>
#include <QMenu>
#include <QPainter>
#include <QToolTip>

namespace imu::ui {

LiveLabel::LiveLabel(const QString& widestText, QWidget* parent)
    : QWidget(parent), widestText_(widestText) {
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

void LiveLabel::setText(const QString& text, const QColor& color) {
    if (text == text_ && color == color_) return;
    text_ = text;
    color_ = color;
    update();
}

void LiveLabel::setAlignment(Qt::Alignment alignment) {
    alignment_ = alignment;
    update();
}

QSize LiveLabel::sizeHint() const {
    const QFontMetrics m = fontMetrics();
    return {m.horizontalAdvance(widestText_) + 4, m.height() + 2};
}

QSize LiveLabel::minimumSizeHint() const {
    const QFontMetrics m = fontMetrics();
    return {m.averageCharWidth() * 6, m.height() + 2};
}

void LiveLabel::paintEvent(QPaintEvent*) {
    QPainter p(this);
    const QRect area = rect().adjusted(1, 0, -1, 0);
    const QString shown = fontMetrics().elidedText(text_, Qt::ElideRight, area.width());
    elided_ = shown != text_;
    p.setPen(color_.isValid() ? color_ : palette().color(QPalette::WindowText));
    p.drawText(area, int(alignment_) | Qt::TextSingleLine, shown);
}

bool LiveLabel::event(QEvent* e) {
    if (e->type() == QEvent::ToolTip) {
        // The whole text when it did not fit; otherwise any tooltip set on the widget.
        const auto* help = static_cast<QHelpEvent*>(e);
        if (elided_)
            QToolTip::showText(help->globalPos(), text_, this);
        else if (!toolTip().isEmpty())
            QToolTip::showText(help->globalPos(), toolTip(), this);
        else
            QToolTip::hideText();
        return true;
    }
    return QWidget::event(e);
}

void LiveLabel::contextMenuEvent(QContextMenuEvent* e) {
    QMenu menu(this);
    menu.addAction(tr("Copy"), this, [this] { QApplication::clipboard()->setText(text_); });
    menu.exec(e->globalPos());
}

void LiveLabel::changeEvent(QEvent* e) {
    // A new font is the one case where the size may change: ask the layout once.
    if (e->type() == QEvent::FontChange) updateGeometry();
    QWidget::changeEvent(e);
}

}  // namespace imu::ui
