#include "ui/forward_dialog.hpp"

#include <QDialogButtonBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QVBoxLayout>

#include "link/mavlink_forwarder.hpp"

namespace imu::ui {

ForwardDialog::ForwardDialog(const QStringList& targets, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Link settings: MAVLink forwarding"));
    auto* intro = new QLabel(
        tr("Every frame from the IMU is sent unchanged to each of these UDP peers, and what they "
           "send goes to the IMU (so they can read and set parameters). One udp:HOST:PORT per "
           "line, e.g. udp:127.0.0.1:14550 for QGroundControl or MAVProxy "
           "(--master udpin:127.0.0.1:14550). Applies to the next connection (a running one is "
           "reconnected)."),
        this);
    intro->setWordWrap(true);
    edit_ = new QPlainTextEdit(targets.join(QLatin1Char('\n')), this);
    edit_->setObjectName(QStringLiteral("forwardTargets"));
    error_ = new QLabel(this);
    error_->setStyleSheet(QStringLiteral("color: #cc2222"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &ForwardDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addWidget(edit_);
    layout->addWidget(error_);
    layout->addWidget(buttons);
    resize(520, 300);
}

QStringList ForwardDialog::targets() const {
    QStringList out;
    for (const QString& line : edit_->toPlainText().split(QLatin1Char('\n'))) {
        const QString t = line.trimmed();
        if (!t.isEmpty()) out << t;
    }
    return out;
}

QString ForwardDialog::check(const QStringList& targets) {
    for (const QString& t : targets) {
        std::string error;
        if (!link::parseForwardTarget(t.toStdString(), error))
            return QStringLiteral("%1: %2").arg(t, QString::fromStdString(error));
    }
    return {};
}

void ForwardDialog::accept() {
    const QString error = check(targets());
    error_->setText(error);
    if (error.isEmpty()) QDialog::accept();
}

}  // namespace imu::ui
