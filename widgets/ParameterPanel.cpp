#include "widgets/ParameterPanel.h"
#include "widgets/FileChooser.h"

#include "loop/BalanceParameters.h"
#include "loop/ParameterPreset.h"
#include "widgets/ParameterField.h"
#include "widgets/ReferencePreview.h"

#include <QAction>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>

namespace zmp::widgets {
namespace {

using State = loop::PendingParameters::State;

QString effectText(const loop::ParameterSpec& spec) {
    return spec.effect == loop::Effect::NextStep ? QObject::tr("next step")
                                                 : QObject::tr("at once");
}

} // namespace

ParameterPanel::ParameterPanel(loop::ParameterSet running, const robot::RobotDescription& robot,
                               QWidget* parent)
    : QWidget(parent)
    , pending_(std::move(running)) {
    setObjectName("parameterPanel");
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(makeButtons());
    auto* reference = new QGroupBox(tr("Reference and gait"), this);
    auto* referenceForm = new QFormLayout(reference);
    auto* controller = new QGroupBox(tr("Controller"), this);
    auto* controllerForm = new QFormLayout(controller);
    const auto specs = pending_.model().specs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        auto* label = new QLabel(QString::fromStdString(specs[i].label), this);
        labels_.push_back(label);
        QWidget* row = makeRow(i);
        (loop::isControllerParameter(specs[i].name) ? controllerForm : referenceForm)
            ->addRow(label, row);
    }
    preview_ = new ReferencePreview(robot, reference);
    referenceForm->addRow(preview_);
    controller_ = new ControllerPanel(controller);
    controllerForm->addRow(controller_);
    connect(controller_, &ControllerPanel::pendingChanged, this, &ParameterPanel::refresh);
    layout->addWidget(reference);
    layout->addWidget(controller);
    layout->addStretch(1);
    showPendingValues();
}

QWidget* ParameterPanel::makeButtons() {
    auto* box = new QWidget(this);
    auto* grid = new QVBoxLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    status_ = new QLabel(box);
    status_->setObjectName("pendingStatus");
    status_->setWordWrap(true);
    message_ = new QLabel(box);
    message_->setObjectName("parameterMessage");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setVisible(false);

    applyAction_ = new QAction(tr("&Apply parameters"), this);
    applyAction_->setObjectName("actionApplyParameters");
    applyAction_->setShortcuts(
        {QKeySequence(Qt::CTRL | Qt::Key_Return), QKeySequence(Qt::CTRL | Qt::Key_Enter)});
    applyAction_->setShortcutContext(Qt::WindowShortcut);
    applyAction_->setToolTip(tr("Send the pending parameters whole (Ctrl+Return)"));
    connect(applyAction_, &QAction::triggered, this, &ParameterPanel::apply);
    addAction(applyAction_);
    revertAction_ = new QAction(tr("&Revert parameters"), this);
    revertAction_->setObjectName("actionRevertParameters");
    revertAction_->setToolTip(tr("Forget the pending edits: back to the running parameters"));
    connect(revertAction_, &QAction::triggered, this, &ParameterPanel::revert);

    applyButton_ = new QPushButton(tr("Apply"), box);
    applyButton_->setObjectName("applyButton");
    applyButton_->setToolTip(applyAction_->toolTip());
    connect(applyButton_, &QPushButton::clicked, this, &ParameterPanel::apply);
    revertButton_ = new QPushButton(tr("Revert"), box);
    revertButton_->setObjectName("revertButton");
    revertButton_->setToolTip(revertAction_->toolTip());
    connect(revertButton_, &QPushButton::clicked, this, &ParameterPanel::revert);
    auto* save = new QPushButton(tr("Save preset…"), box);
    save->setObjectName("savePresetButton");
    save->setToolTip(tr("Write the pending parameters to a JSON file"));
    connect(save, &QPushButton::clicked, this, &ParameterPanel::savePresetAs);
    auto* load = new QPushButton(tr("Load preset…"), box);
    load->setObjectName("loadPresetButton");
    load->setToolTip(tr("Make a JSON file's parameters the pending ones"));
    connect(load, &QPushButton::clicked, this, &ParameterPanel::loadPresetFrom);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(applyButton_);
    buttons->addWidget(revertButton_);
    auto* presets = new QHBoxLayout;
    presets->addWidget(save);
    presets->addWidget(load);
    grid->addWidget(status_);
    grid->addLayout(buttons);
    grid->addLayout(presets);
    grid->addWidget(message_);
    return box;
}

QWidget* ParameterPanel::makeEditor(std::size_t index) {
    const auto& spec = pending_.model().specs()[index];
    if (spec.isChoice()) {
        auto* combo = new QComboBox(this);
        for (const auto& c : spec.choices) {
            combo->addItem(QString::fromStdString(c));
        }
        connect(combo, &QComboBox::currentIndexChanged, this,
                [this, index](int choice) { onChosen(index, choice); });
        return combo;
    }
    auto* field = new ParameterField(spec, this);
    connect(field, &ParameterField::entered, this, [this, index] { onEntered(index); });
    connect(field, &QLineEdit::textEdited, this, &ParameterPanel::refresh); // Apply takes it
    return field;
}

QWidget* ParameterPanel::makeRow(std::size_t index) {
    const auto& spec = pending_.model().specs()[index];
    auto* row = new QWidget(this);
    auto* column = new QVBoxLayout(row);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(1);
    QWidget* editor = makeEditor(index);
    editor->setObjectName(QString::fromStdString("edit-" + spec.name));
    QString range;
    if (!spec.isChoice()) {
        range = tr("\nRange %1 to %2 %3")
                    .arg(QString::number(spec.min), QString::number(spec.max),
                         QString::fromStdString(spec.unit));
    }
    editor->setToolTip(QString::fromStdString(spec.description) + range +
                       (spec.effect == loop::Effect::NextStep
                            ? tr("\nTakes effect at the next step.")
                            : tr("\nTakes effect at once.")));
    auto* unit = new QLabel(QString::fromStdString(spec.unit), row);
    unit->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("rad·s/m")));
    auto* mark = new QLabel(row);
    mark->setObjectName(QString::fromStdString("pending-" + spec.name));
    mark->setMinimumWidth(fontMetrics().horizontalAdvance(tr("pending, next step")));
    auto* problem = new QLabel(row);
    problem->setObjectName(QString::fromStdString("problem-" + spec.name));
    problem->setWordWrap(true);
    problem->setStyleSheet(QStringLiteral("color: #c02020"));
    problem->setVisible(false);
    auto* line = new QHBoxLayout;
    line->addWidget(editor, 1);
    line->addWidget(unit);
    line->addWidget(mark);
    column->addLayout(line);
    column->addWidget(problem);
    editors_.push_back(editor);
    marks_.push_back(mark);
    problems_.push_back(problem);
    locked_.emplace_back();
    return row;
}

double ParameterPanel::pendingValue(const std::string& name) const {
    return pending_.value(pending_.model().indexOf(name));
}

loop::ParameterSet ParameterPanel::pendingSet() const {
    return pending_.running().withValues(
        std::vector<double>(pending_.values().begin(), pending_.values().end()));
}

bool ParameterPanel::hasPendingChanges() const {
    return pending_.hasChanges() || controller_->pending();
}

QWidget* ParameterPanel::editor(const std::string& name) const {
    const auto i = pending_.model().find(name);
    return i ? editors_[*i] : nullptr;
}

QString ParameterPanel::message() const {
    return message_->isHidden() ? QString() : message_->text();
}

void ParameterPanel::onEntered(std::size_t index) {
    auto* field = static_cast<ParameterField*>(editors_[index]);
    const auto& spec = pending_.model().specs()[index];
    QString problem;
    if (const auto value = field->typedValue()) {
        try {
            pending_.set(index, *value);
            field->showValue(*value);
        } catch (const loop::ParameterError& e) {
            problem = QString::fromUtf8(e.what());
        }
    } else {
        problem =
            tr("%1: '%2' is not a number (range %3 to %4 %5)")
                .arg(QString::fromStdString(spec.name), field->text(), QString::number(spec.min),
                     QString::number(spec.max), QString::fromStdString(spec.unit));
    }
    // Refused: the typed text stays, marked, with why; the pending value is the one it was.
    field->setProblem(problem);
    problems_[index]->setText(problem);
    problems_[index]->setVisible(!problem.isEmpty());
    refresh();
}

void ParameterPanel::onChosen(std::size_t index, int choice) {
    pending_.set(index, choice); // a combo box offers only the model's choices
    refresh();
}

bool ParameterPanel::commitFields() {
    bool ok = true;
    for (std::size_t i = 0; i < editors_.size(); ++i) {
        if (auto* field = qobject_cast<ParameterField*>(editors_[i])) {
            if (!field->isUnchanged()) {
                onEntered(i);
            }
            ok = ok && field->problem().isEmpty();
        }
    }
    return ok;
}

std::optional<QString> ParameterPanel::takeTyped() {
    if (!commitFields()) {
        return tr("a value is refused (marked in red)");
    }
    if (!preview_->problem().isEmpty()) {
        return preview_->problem();
    }
    return std::nullopt;
}

void ParameterPanel::lock(const std::string& name, const QString& why) {
    const auto i = pending_.model().find(name);
    if (!i) {
        return;
    }
    locked_[*i] = why;
    editors_[*i]->setToolTip(why);
    refresh();
}

void ParameterPanel::apply() {
    if (const auto problem = takeTyped()) {
        showMessage(tr("Not applied: %1; nothing was sent.").arg(*problem), true);
        return;
    }
    if (pending_.hasChanges()) {
        emit edited(std::make_shared<const loop::ParameterSet>(pending_.take()));
    }
    if (const auto model = controller_->pending()) {
        emit svrChosen(model);
        controller_->pendingApplied();
    }
    message_->setVisible(false);
    refresh();
}

void ParameterPanel::revert() {
    pending_.revert();
    controller_->revert();
    message_->setVisible(false);
    showPendingValues();
}

void ParameterPanel::setAppliedVersion(quint32 version) {
    pending_.applied(version);
    refresh();
}

void ParameterPanel::setRunningModel(ControllerPanel::Model model) {
    controller_->setRunning(std::move(model));
}

bool ParameterPanel::takeAll(const std::function<std::vector<double>()>& values, QString* error) {
    try {
        pending_.setAll(values());
    } catch (const std::exception& e) {
        const QString why = QString::fromUtf8(e.what());
        showMessage(tr("Not loaded, nothing changed: %1").arg(why), true);
        if (error) {
            *error = why;
        }
        return false;
    }
    showPendingValues();
    return true;
}

bool ParameterPanel::setPending(const loop::ParameterSet& set, QString* error) {
    return takeAll([&set] { return std::vector<double>(set.values().begin(), set.values().end()); },
                   error);
}

QString ParameterPanel::toJson() const {
    return QString::fromStdString(loop::parametersJson(pending_.model(), pending_.values()));
}

bool ParameterPanel::fromJson(const QString& json, QString* error) {
    const std::string text = json.toStdString();
    return takeAll([this, &text] { return loop::parametersFromJson(pending_.model(), text); },
                   error);
}

bool ParameterPanel::savePreset(const QString& path) {
    if (!commitFields()) {
        showMessage(tr("Not saved: a value is refused (marked in red)."), true);
        return false;
    }
    try {
        loop::preset::save(path, pendingSet());
    } catch (const std::exception& e) {
        showMessage(tr("Not saved: %1").arg(QString::fromUtf8(e.what())), true);
        return false;
    }
    showMessage(tr("Pending parameters saved to %1").arg(path), false);
    return true;
}

bool ParameterPanel::loadPreset(const QString& path) {
    if (!takeAll([this, &path] { return loop::preset::load(path, pending_.model()); }, nullptr)) {
        return false;
    }
    showMessage(tr("Preset %1 loaded: pending until applied").arg(path), false);
    return true;
}

void ParameterPanel::savePresetAs() {
    FileChoice choice{tr("Save parameter preset"), presetFolder_, tr("Presets (*.json)")};
    choice.accept = QFileDialog::AcceptSave;
    choice.mode = QFileDialog::AnyFile;
    choice.defaultSuffix = QStringLiteral("json");
    chooseFile(this, choice, [this](const QString& path) {
        presetFolder_ = QFileInfo(path).absolutePath();
        savePreset(path);
    });
}

void ParameterPanel::loadPresetFrom() {
    chooseFile(this,
               {tr("Load parameter preset"), presetFolder_, tr("Presets (*.json);;All files (*)")},
               [this](const QString& path) {
                   presetFolder_ = QFileInfo(path).absolutePath();
                   loadPreset(path);
               });
}

void ParameterPanel::showPendingValues() {
    for (std::size_t i = 0; i < editors_.size(); ++i) {
        const double value = pending_.value(i);
        if (auto* field = qobject_cast<ParameterField*>(editors_[i])) {
            field->showValue(value);
        } else if (auto* combo = qobject_cast<QComboBox*>(editors_[i])) {
            const QSignalBlocker block(combo);
            combo->setCurrentIndex(static_cast<int>(value));
        }
        problems_[i]->setVisible(false);
    }
    refresh();
}

void ParameterPanel::showMessage(const QString& text, bool problem) {
    message_->setText(text);
    message_->setStyleSheet(problem ? QStringLiteral("color: #c02020") : QString());
    message_->setVisible(true);
}

void ParameterPanel::refresh() {
    const auto specs = pending_.model().specs();
    const std::vector<bool> inUse = loop::parametersInUse(pending_.model(), pending_.values());
    QStringList changed;
    bool refused = false;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const State state = pending_.state(i);
        QString text = effectText(specs[i]);
        QString style = QStringLiteral("color: gray");
        if (state == State::Pending) {
            text = tr("pending, %1").arg(effectText(specs[i]));
            style = QStringLiteral("color: #b06000; font-weight: bold");
            changed << QString::fromStdString(specs[i].label);
        } else if (state == State::Sent) {
            text =
                specs[i].effect == loop::Effect::NextStep ? tr("sent, at next step") : tr("sent");
            style = QStringLiteral("color: #0060b0");
        }
        if (!locked_[i].isEmpty()) {
            text = locked_[i];
            style = QStringLiteral("color: gray");
        }
        marks_[i]->setText(text);
        marks_[i]->setStyleSheet(style);
        marks_[i]->setProperty("state", static_cast<int>(state));
        QFont font = labels_[i]->font();
        font.setBold(state == State::Pending);
        labels_[i]->setFont(font);
        editors_[i]->setEnabled(inUse[i] && locked_[i].isEmpty());
        labels_[i]->setEnabled(inUse[i]);
        const bool refusedHere = !problems_[i]->isHidden();
        refused = refused || refusedHere;
        const auto* field = qobject_cast<const ParameterField*>(editors_[i]);
        if (state != State::Pending && field && !field->isUnchanged()) {
            changed << QString::fromStdString(specs[i].label) +
                           (refusedHere ? tr(" (refused)") : tr(" (typed)"));
        }
    }
    if (controller_->pending()) {
        changed << tr("SVR model");
    }
    preview_->preview(pending_.running(), pending_.values());
    const bool ready = !refused && preview_->problem().isEmpty();
    status_->setText(changed.isEmpty()
                         ? tr("No pending changes: the fields show the parameters in use.")
                         : tr("Pending (not sent): %1").arg(changed.join(QStringLiteral(", "))));
    applyButton_->setEnabled(!changed.isEmpty() && ready);
    applyAction_->setEnabled(!changed.isEmpty() && ready);
    revertButton_->setEnabled(!changed.isEmpty() || refused);
    revertAction_->setEnabled(revertButton_->isEnabled());
}

} // namespace zmp::widgets
