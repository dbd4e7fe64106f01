#pragma once
// The options of one of the paper's experiments, asked from the console's Experiments menu: the
// same options, defaults and limits as `zmpctl experiment table1|table2|sweep|figures`
// (experiment/ExperimentLimits.h, the same text syntax: "1.8,2.4", "0:0.25:6"), refused where
// typed and never replaced. Not modal: the live window's emergency stop stays within reach.

#include "experiment/ExperimentReport.h"
#include "experiment/ExperimentSetup.h"

#include <QDialog>
#include <QString>

#include <map>
#include <optional>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;

namespace zmp::widgets {

class ExperimentDialog : public QDialog {
    Q_OBJECT
public:
    enum class Kind { Table1, Table2, Sweep, Figures };

    /// What Run asks for: the setup without its robot and SVR (the caller's), the body that runs
    /// it, whether it walks with the SVR.
    struct Request {
        experiment::ExperimentSetup setup;
        experiment::ExperimentBody body;
        bool needsSvr = false;
    };

    /// `folder`: the sessions' folder proposed (editable).
    ExperimentDialog(Kind kind, const QString& folder, QWidget* parent = nullptr);

    Kind kind() const { return kind_; }
    /// "table1", "table2", "sweep", "figures": zmpctl experiment's subcommand.
    static QString nameOf(Kind kind);
    /// The field of the option named as on zmpctl's command line ("seeds", "swing-times",
    /// "alpha", "h", "output"); null when this experiment has none.
    QLineEdit* field(const QString& option) const;
    QComboBox* choice(const QString& option) const;
    /// Table 2's controllers, one box each ("svr", "pd", "none").
    QCheckBox* controllerBox(const QString& name) const;
    QPushButton* runButton() const { return run_; }
    QString message() const;
    /// Says why a run could not start (the fields keep what was typed).
    void refuse(const QString& why);

    /// The request the fields make, each checked by core's rules before anything walks or is
    /// made; nullopt with message() naming the option and what is wrong.
    std::optional<Request> request();

signals:
    /// Run was pressed and request() was made.
    void runAsked(const widgets::ExperimentDialog::Request& request);

private:
    QLineEdit* addField(const QString& option, const QString& label, const QString& text,
                        const QString& tip);
    QComboBox* addChoice(const QString& option, const QString& label, const QStringList& items);
    Request make() const;
    void take();

    Kind kind_;
    QFormLayout* form_ = nullptr;
    std::map<QString, QLineEdit*> fields_;
    std::map<QString, QComboBox*> choices_;
    std::map<QString, QCheckBox*> controllers_;
    QLabel* message_ = nullptr;
    QPushButton* run_ = nullptr;
};

} // namespace zmp::widgets
