#include "ui/connection_toolbar.hpp"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>

#include "link/port_watcher.hpp"

namespace imu::ui {

ConnectionToolbar::ConnectionToolbar(QWidget* parent) : QToolBar(tr("Connection"), parent) {
    setObjectName(QStringLiteral("connectionToolbar"));
    type_ = new QComboBox(this);
    type_->addItem(tr("Serial"), QStringLiteral("serial"));
    type_->addItem(tr("TCP"), QStringLiteral("tcp"));
    type_->addItem(tr("UDP"), QStringLiteral("udp"));
    type_->addItem(tr("Log file"), QStringLiteral("replay"));  // a .tlog played as a link
    target_ = new QComboBox(this);
    target_->setEditable(true);
    target_->setMinimumContentsLength(34);
    target_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    baud_ = new QComboBox(this);
    baud_->addItem(tr("auto"), QStringLiteral("auto"));
    for (int b : {921600, 460800, 230400, 115200, 57600}) baud_->addItem(QString::number(b), b);
    connect_ = new QPushButton(tr("Connect"), this);
    state_ = new QLabel(tr("disconnected"), this);
    state_->setMinimumWidth(220);
    addWidget(new QLabel(tr(" Link "), this));
    addWidget(type_);
    addWidget(target_);
    addWidget(new QLabel(tr(" Baud "), this));
    addWidget(baud_);
    addWidget(connect_);
    addSeparator();
    record_ = addAction(tr("\u25CF Record"));
    record_->setObjectName(QStringLiteral("recordAction"));
    record_->setCheckable(true);
    setRecordingAllowed(true);
    forward_ = addAction(QString());
    forward_->setObjectName(QStringLiteral("forwardAction"));
    setForwardCount(0);
    addSeparator();
    addWidget(state_);

    connect(type_, &QComboBox::currentIndexChanged, this, &ConnectionToolbar::typeChanged);
    connect(connect_, &QPushButton::clicked, this, [this] {
        if (connected_)
            emit disconnectRequested();
        else
            emit connectRequested(spec());
    });
    typeChanged();
}

ConnectionToolbar::~ConnectionToolbar() = default;  // the watcher's thread stops first

QString ConnectionToolbar::portLabel(const link::PortInfo& p) {
    QString label = QString::fromStdString(p.name);
    if (!p.description.empty() && p.description != p.name)
        label += QStringLiteral("  ") + QString::fromStdString(p.description);
    if (!p.usbId().empty()) label += QStringLiteral(" [%1]").arg(QString::fromStdString(p.usbId()));
    return label;
}

void ConnectionToolbar::updateWatcher() {
    // The port list is watched only while it is of use: serial chosen, not connected.
    const bool wanted = type_->currentData().toString() == QLatin1String("serial") && !connected_;
    if (wanted && !watcher_) {
        watcher_ = std::make_unique<link::PortWatcher>(
            [this](const std::vector<link::PortInfo>&, const std::vector<link::PortInfo>&) {
                // Watcher thread: let the GUI thread read the new list.
                QMetaObject::invokeMethod(
                    this,
                    [this] {
                        if (watcher_) showPorts(watcher_->ports());
                    },
                    Qt::QueuedConnection);
            });
        watcher_->start();
        showPorts(watcher_->ports());
    } else if (!wanted && watcher_) {
        watcher_.reset();
    }
}

void ConnectionToolbar::typeChanged() {
    const QString type = type_->currentData().toString();
    baud_->setEnabled(type == QLatin1String("serial") && !connected_);
    target_->clear();
    ports_.clear();
    if (type == QLatin1String("tcp")) target_->setEditText(QStringLiteral("localhost:5760"));
    if (type == QLatin1String("udp")) target_->setEditText(QStringLiteral("14550"));
    target_->setToolTip(type == QLatin1String("replay")
                            ? tr("Path of a .tlog (or File > Open log...)")
                            : QString());
    updateWatcher();
}

void ConnectionToolbar::showPorts(std::vector<link::PortInfo> ports) {
    if (type_->currentData().toString() != QLatin1String("serial") || ports == ports_) return;
    const QString current = target_->currentText();
    const QString currentPath =
        target_->currentIndex() >= 0 && target_->itemText(target_->currentIndex()) == current
            ? target_->currentData().toString()
            : current.trimmed();
    ports_ = std::move(ports);
    target_->clear();
    int keep = -1;
    for (const auto& p : ports_) {
        const QString path = QString::fromStdString(p.name);
        target_->addItem(portLabel(p), path);
        QString tip = QString::fromStdString(p.transport);
        if (!p.manufacturer.empty() || !p.product.empty())
            tip += QStringLiteral(": %1 %2").arg(QString::fromStdString(p.manufacturer),
                                                 QString::fromStdString(p.product));
        if (!p.serialNumber.empty())
            tip += QStringLiteral(", serial number %1").arg(QString::fromStdString(p.serialNumber));
        target_->setItemData(target_->count() - 1, tip, Qt::ToolTipRole);
        if (path == currentPath) keep = target_->count() - 1;
    }
    if (keep >= 0)
        target_->setCurrentIndex(keep);
    else
        target_->setEditText(currentPath.isEmpty() && !ports_.empty() ? target_->itemText(0)
                                                                      : currentPath);
}

QString ConnectionToolbar::spec() const {
    const QString type = type_->currentData().toString();
    QString target = target_->currentText().trimmed();
    const int i = target_->currentIndex();
    if (i >= 0 && target_->itemText(i).trimmed() == target && target_->itemData(i).isValid())
        target = target_->itemData(i).toString();
    if (type == QLatin1String("serial"))
        return QStringLiteral("serial:%1:%2").arg(target, baud_->currentData().toString());
    return type + QLatin1Char(':') + target;
}

void ConnectionToolbar::setSpec(const QString& spec) {
    QString type = spec.section(QLatin1Char(':'), 0, 0);
    QString rest = spec.section(QLatin1Char(':'), 1);
    if (spec.startsWith(QLatin1Char('/'))) {  // a bare device path is a serial spec
        type = QStringLiteral("serial");
        rest = spec;
    }
    const int i = type_->findData(type);
    if (i < 0) return;
    type_->setCurrentIndex(i);
    if (type == QLatin1String("serial")) {
        const QString baud = rest.section(QLatin1Char(':'), -1);
        const int b = baud_->findText(baud);
        if (b >= 0 && rest.contains(QLatin1Char(':'))) {
            baud_->setCurrentIndex(b);
            rest = rest.section(QLatin1Char(':'), 0, -2);
        }
    }
    target_->setEditText(rest);
}

void ConnectionToolbar::setForwardCount(int peers) {
    forward_->setText(peers > 0 ? tr("⇄ Forward (%1)").arg(peers) : tr("⇄ Forward..."));
    forward_->setToolTip(
        tr("MAVLink forwarding: share this link with QGroundControl, MAVProxy... "
           "over UDP"));
}

void ConnectionToolbar::setRecordingAllowed(bool allowed) {
    record_->setEnabled(allowed);
    record_->setToolTip(
        allowed ? tr("Record every connection to a .tlog (folder and names: File > Log settings)")
                : tr("Replays are not recorded"));
}

void ConnectionToolbar::setState(const LinkStateView& view) {
    if (view == shown_) return;  // called at display rate
    shown_ = view;
    connected_ = view.state != vehicle::LinkState::Disconnected;
    connect_->setText(connected_ ? tr("Disconnect") : tr("Connect"));
    type_->setEnabled(!connected_);
    target_->setEnabled(!connected_);
    baud_->setEnabled(!connected_ && type_->currentData().toString() == QLatin1String("serial"));
    const QColor color = view.color.isValid() ? view.color : QColor(0x88, 0x88, 0x88);
    const bool bad = view.state == vehicle::LinkState::Failed ||
                     view.state == vehicle::LinkState::CommunicationLost;
    state_->setText(
        QStringLiteral("<span style='color:%1'>&#9679;</span> %2%3%4%5")
            .arg(color.name(), bad ? QStringLiteral("<b>") : QString(),
                 view.headline.toHtmlEscaped(), bad ? QStringLiteral("</b>") : QString(),
                 view.detail.isEmpty() ? QString()
                                       : QStringLiteral(" — ") + view.detail.toHtmlEscaped()));
    state_->setToolTip(view.explanation);
    updateWatcher();
}

QString ConnectionToolbar::stateText() const {
    QString text = shown_.headline;
    if (!shown_.detail.isEmpty()) text += QStringLiteral(" — ") + shown_.detail;
    return text;
}

}  // namespace imu::ui
