#pragma once
// A one-line text for values that change while the user watches (rates, ages, link counters).
// Unlike QLabel, a new text only repaints the widget: it never asks its layout to run again
// (QLabel::setText does, and a word-wrapped or rich-text QLabel lays its text out as a document
// each time: at display rate that was several % of a core). Its size comes from a sample of the
// widest text it is meant to show; a longer text is elided and shown whole in the tooltip.
// The context menu copies the text.
#include <QColor>
#include <QWidget>

namespace imu::ui {

class LiveLabel : public QWidget {
    Q_OBJECT
  public:
    explicit LiveLabel(const QString& widestText, QWidget* parent = nullptr);

    // An invalid colour means the palette's text colour.
    void setText(const QString& text, const QColor& color = QColor());
    QString text() const { return text_; }
    QColor color() const { return color_; }
    void setAlignment(Qt::Alignment alignment);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

  protected:
    void paintEvent(QPaintEvent*) override;
    bool event(QEvent* e) override;
    void contextMenuEvent(QContextMenuEvent* e) override;
    void changeEvent(QEvent* e) override;

  private:
    QString text_;
    QString widestText_;
    QColor color_;
    Qt::Alignment alignment_ = Qt::AlignLeft | Qt::AlignVCenter;
    bool elided_ = false;  // as last painted
};

}  // namespace imu::ui
