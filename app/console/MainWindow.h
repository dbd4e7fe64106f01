#pragma once

#include <QMainWindow>

namespace zmp::app {

/// The console's main window: menus and status bar; it wires widgets to core, nothing more.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

public slots:
    void showAbout();

private:
    void createMenus();
};

} // namespace zmp::app
