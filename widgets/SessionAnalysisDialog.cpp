#include "widgets/SessionAnalysisDialog.h"

#include "widgets/ParameterField.h"
#include "widgets/ParameterPanel.h"
#include "widgets/SessionEstimateText.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace zmp::widgets {

SessionAnalysisDialog::SessionAnalysisDialog(const QString& name, const QString& title,
                                             QWidget* parent)
    : QDialog(parent)
    , name_(name) {
    setObjectName(name + QStringLiteral("Dialog"));
    setWindowTitle(title);
    setModal(false);
    content_ = new QVBoxLayout(this);
    sources_ = new QLabel(this);
    sources_->setObjectName(name + QStringLiteral("Sources"));
    sources_->setWordWrap(true);
    content_->addWidget(sources_);
}

QPushButton* SessionAnalysisDialog::finish(const QString& action, const QString& tooltip) {
    message_ = new QLabel(this);
    message_->setObjectName(name_ + QStringLiteral("Message"));
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    content_->addWidget(message_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto* other = buttons->addButton(tr("Other sessions…"), QDialogButtonBox::ActionRole);
    other->setObjectName(name_ + QStringLiteral("OtherSessions"));
    connect(other, &QPushButton::clicked, this, &SessionAnalysisDialog::chooseSessions);
    auto* button = buttons->addButton(action, QDialogButtonBox::ActionRole);
    button->setObjectName(name_ + QStringLiteral("ActionButton"));
    button->setToolTip(tooltip);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    content_->addWidget(buttons);
    return button;
}

QString SessionAnalysisDialog::message() const {
    return message_ ? message_->text() : QString();
}

void SessionAnalysisDialog::setSources(const QString& text) {
    sources_->setText(text);
}

void SessionAnalysisDialog::showReading(const QStringList& paths) {
    sources_->setText(tr("Reading %n session(s)…", nullptr, static_cast<int>(paths.size())));
}

void SessionAnalysisDialog::setMessage(const QString& text) {
    if (message_) {
        message_->setText(text);
    }
}

bool SessionAnalysisDialog::putPending(ParameterPanel& panel,
                                       const session::EstimatedParameters& plan) {
    if (plan.changes.empty()) {
        setMessage(planText(plan, QString()));
        return false;
    }
    for (const loop::ParameterSpec& spec : panel.running().model().specs()) {
        const auto* field = qobject_cast<const ParameterField*>(panel.editor(spec.name));
        if (field && !field->isUnchanged()) {
            setMessage(tr("Not put in, nothing changed: %1 holds '%2', typed and not entered; "
                          "press Enter to take it, or Revert, then try again.")
                           .arg(QString::fromStdString(spec.label), field->text()));
            return false;
        }
    }
    if (QString why; !panel.setPending(plan.set, &why)) {
        setMessage(tr("Refused, nothing changed: %1").arg(why));
        return false;
    }
    setMessage(planText(plan, tr("Pending now (not applied; Apply sends them)")));
    return true;
}

} // namespace zmp::widgets
