#pragma once

#include <QDialog>
#include <QList>

class QAction;
class QTableWidget;

namespace ssl::app {

// Help → Keyboard shortcuts: every action with a shortcut, in the order
// given (the window lists its toolbars first: HALT on Space at the top).
class ShortcutsDialog : public QDialog
{
    Q_OBJECT
public:
    explicit ShortcutsDialog(const QList<QAction *> &actions, QWidget *parent = nullptr);
    QTableWidget *table() const { return m_table; }

private:
    QTableWidget *m_table;
};

} // namespace ssl::app
