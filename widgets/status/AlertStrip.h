#pragma once

#include <QString>
#include <QWidget>

#include <vector>

class QVBoxLayout;
class QLabel;

namespace ssl::widgets {

// The window's one place for what needs the operator now: one coloured row
// per alert (red: critical, amber: warning, grey: notice), newest first,
// each with a button that clears it. Hidden when there is nothing to show;
// at most kMaxRows rows, then "+N more" (the field stays in view).
class AlertStrip : public QWidget
{
    Q_OBJECT
public:
    enum class Severity { Critical, Warning, Notice };
    struct Item
    {
        QString key; // returned by dismissed()
        QString text;
        Severity severity = Severity::Warning;
        bool operator==(const Item &o) const { return key == o.key && text == o.text && severity == o.severity; }
    };
    static constexpr int kMaxRows = 4;

    explicit AlertStrip(QWidget *parent = nullptr);
    // Newest first; rebuilt only when something changed.
    void setItems(const std::vector<Item> &items);
    const std::vector<Item> &items() const { return m_items; }
    // Strong colours for a bright hall.
    void setHighContrast(bool on);
    static QColor background(Severity severity, bool highContrast);

Q_SIGNALS:
    void dismissed(const QString &key);

private:
    void rebuild();

    std::vector<Item> m_items;
    QVBoxLayout *m_layout;
    bool m_highContrast = false;
};

} // namespace ssl::widgets
