#include "ui/connection_toolbar.hpp"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>

namespace imu::ui {

ConnectionToolbar::ConnectionToolbar(QWidget* parent) : QToolBar(tr("Connection"), parent) {
    setObjectName(QStringLiteral("connectionToolbar"));
    type_ = new QComboBox(this);
    type_->addItem(tr("Synthetic"), QStringLiteral("synthetic"));
    type_->addItem(tr("Serial"), QStringLiteral("serial"));
    type_->addItem(tr("TCP"), QStringLiteral("tcp"));
    type_->addItem(tr("UDP"), QStringLiteral("udp"));
    target_ = new QComboBox(this);
    target_->setEditable(true);
    target_->setMinimumContentsLength(22);
    target_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    baud_ = new QComboBox(this);
    baud_->addItem(tr("auto"), QStringLiteral("auto"));
    for (int b : {921600, 460800, 230400, 115200, 57600}) baud_->addItem(QString::number(b), b);
    connect_ = new QPushButton(tr("Connect"), this);
    state_ = new QLabel(tr("disconnected"), this);
    state_->setMinimumWidth(180);
    addWidget(new QLabel(tr(" Link "), this));
    addWidget(type_);
    addWidget(target_);
    addWidget(new QLabel(tr(" Baud "), this));
    addWidget(baud_);
    addWidget(connect_);
    addSeparator();
    addWidget(state_);

    // Port list refresh while the serial type is chosen (the link layer's hotplug list plugs in
    // here once it exists).
    portTimer_ = new QTimer(this);
    portTimer_->setInterval(1000);
    connect(portTimer_, &QTimer::timeout, this, &ConnectionToolbar::refreshPorts);
    connect(type_, &QComboBox::currentIndexChanged, this, &ConnectionToolbar::typeChanged);
    connect(connect_, &QPushButton::clicked, this, [this] {
        if (connected_)
            emit disconnectRequested();
        else
            emit connectRequested(spec());
    });
    typeChanged();
}

void ConnectionToolbar::typeChanged() {
    const QString type = type_->currentData().toString();
    baud_->setEnabled(type == QLatin1String("serial"));
    target_->clear();
    if (type == QLatin1String("serial")) {
        refreshPorts();
        portTimer_->start();
        return;
    }
    portTimer_->stop();
    if (type == QLatin1String("tcp")) target_->setEditText(QStringLiteral("localhost:5760"));
    if (type == QLatin1String("udp")) target_->setEditText(QStringLiteral("14550"));
    if (type == QLatin1String("synthetic")) {
        target_->addItems({QStringLiteral("100"), QStringLiteral("1000")});
        target_->setEditText(QStringLiteral("100"));
    }
}

void ConnectionToolbar::refreshPorts() {
    QStringList ports;
    for (const QString& pattern :
         {QStringLiteral("ttyUSB*"), QStringLiteral("ttyACM*"), QStringLiteral("ttyS[0-3]")})
        for (const QString& name : QDir(QStringLiteral("/dev")).entryList({pattern}, QDir::System))
            ports << QStringLiteral("/dev/") + name;
    QStringList shown;
    for (int i = 0; i < target_->count(); ++i) shown << target_->itemText(i);
    if (shown == ports) return;
    const QString current = target_->currentText();
    target_->clear();
    target_->addItems(ports);
    target_->setEditText(current.isEmpty() && !ports.isEmpty() ? ports.first() : current);
}

QString ConnectionToolbar::spec() const {
    const QString type = type_->currentData().toString();
    const QString target = target_->currentText().trimmed();
    if (type == QLatin1String("serial"))
        return QStringLiteral("serial:%1:%2").arg(target, baud_->currentData().toString());
    return type + QLatin1Char(':') + target;
}

void ConnectionToolbar::setSpec(const QString& spec) {
    const QString type = spec.section(QLatin1Char(':'), 0, 0);
    const int i = type_->findData(type);
    if (i < 0) return;
    type_->setCurrentIndex(i);
    QString rest = spec.section(QLatin1Char(':'), 1);
    if (type == QLatin1String("serial")) {
        const QString baud = rest.section(QLatin1Char(':'), -1);
        const int b = baud_->findText(baud);
        if (b >= 0) {
            baud_->setCurrentIndex(b);
            rest = rest.section(QLatin1Char(':'), 0, -2);
        }
    }
    target_->setEditText(rest);
}

void ConnectionToolbar::setState(vehicle::LinkState state, const QString& detail) {
    connected_ = state != vehicle::LinkState::Disconnected;
    connect_->setText(connected_ ? tr("Disconnect") : tr("Connect"));
    type_->setEnabled(!connected_);
    target_->setEnabled(!connected_);
    static const char* const colors[] = {"#888", "#c80", "#1a8a2a", "#c80"};
    state_->setText(QStringLiteral("<span style='color:%1'>&#9679;</span> %2 %3")
                        .arg(QLatin1String(colors[int(state)]),
                             QLatin1String(vehicle::toString(state)), detail.toHtmlEscaped()));
}

}  // namespace imu::ui
