#pragma once

#include <QMainWindow>

namespace ssl::widgets {
class ControllerDesignPanel;
}

namespace ssl::app {

// The station's window: dockable panels, menus and shortcuts; no logic of its own.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    widgets::ControllerDesignPanel *controllerDesign() const { return m_controllerDesign; }

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void buildMenus();
    widgets::ControllerDesignPanel *m_controllerDesign;
};

} // namespace ssl::app
