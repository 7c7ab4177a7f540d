#pragma once

#include <QObject>

class QSocketNotifier;

namespace ssl::app {

// SIGTERM and SIGINT (a desktop session's logout, Ctrl+C in the terminal)
// turned into a Qt signal on the GUI thread, so the window closes as its
// Quit action does: settings saved, ports closed, robots stopped. The
// handler only writes one byte to a socket pair (async-signal-safe); a
// QSocketNotifier reads it in the event loop. One instance per process.
class QuitOnSignal : public QObject
{
    Q_OBJECT
public:
    explicit QuitOnSignal(QObject *parent = nullptr);
    ~QuitOnSignal() override;
    bool installed() const { return m_notifier != nullptr; }

Q_SIGNALS:
    void received(int signalNumber);

private:
    QSocketNotifier *m_notifier = nullptr;
};

} // namespace ssl::app
