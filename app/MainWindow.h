#pragma once
#include <QMainWindow>

namespace isolab {

/// The thin main window: builds docks and actions and wires them to the Project.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

private:
    void buildMenus();
};

} // namespace isolab
