#include "widgets/status/AlertStrip.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

namespace ssl::widgets {

AlertStrip::AlertStrip(QWidget *parent)
    : QWidget(parent)
    , m_layout(new QVBoxLayout(this))
{
    m_layout->setContentsMargins(0, 0, 0, 0);
    m_layout->setSpacing(1);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
    hide();
}

QColor AlertStrip::background(Severity severity, bool highContrast)
{
    switch (severity) {
    case Severity::Critical: return highContrast ? QColor(200, 0, 0) : QColor(210, 40, 40);
    case Severity::Warning: return highContrast ? QColor(255, 200, 0) : QColor(240, 170, 40);
    case Severity::Notice: return highContrast ? QColor(0, 0, 0) : QColor(90, 90, 100);
    }
    return {};
}

void AlertStrip::setItems(const std::vector<Item> &items)
{
    if (items == m_items)
        return;
    m_items = items;
    rebuild();
}

void AlertStrip::setHighContrast(bool on)
{
    m_highContrast = on;
    rebuild();
}

void AlertStrip::rebuild()
{
    while (QLayoutItem *item = m_layout->takeAt(0)) {
        if (QWidget *w = item->widget()) {
            w->hide();
            w->deleteLater(); // a row's own button may be emitting
        }
        delete item;
    }
    const int shown = std::min(static_cast<int>(m_items.size()), kMaxRows);
    for (int i = 0; i < shown; ++i) {
        const Item &it = m_items[static_cast<std::size_t>(i)];
        auto *row = new QWidget;
        row->setObjectName(QStringLiteral("alert"));
        row->setAutoFillBackground(true);
        QPalette pal = row->palette();
        const QColor bg = background(it.severity, m_highContrast);
        const QColor fg = it.severity == Severity::Warning ? Qt::black : Qt::white;
        pal.setColor(QPalette::Window, bg);
        pal.setColor(QPalette::WindowText, fg);
        pal.setColor(QPalette::ButtonText, fg);
        row->setPalette(pal);
        auto *layout = new QHBoxLayout(row);
        layout->setContentsMargins(8, 2, 2, 2);
        auto *label = new QLabel(it.text);
        QFont f = label->font();
        f.setBold(true);
        label->setFont(f);
        label->setPalette(pal);
        layout->addWidget(label, 1);
        auto *clear = new QToolButton;
        clear->setText(tr("✕"));
        clear->setToolTip(tr("Clear this alert (it comes back if the condition ends and returns)"));
        clear->setAutoRaise(true);
        clear->setPalette(pal);
        const QString key = it.key;
        connect(clear, &QToolButton::clicked, this, [this, key] { Q_EMIT dismissed(key); });
        layout->addWidget(clear);
        m_layout->addWidget(row);
    }
    if (static_cast<int>(m_items.size()) > kMaxRows) {
        auto *more = new QLabel(tr("  + %1 more").arg(static_cast<int>(m_items.size()) - kMaxRows));
        m_layout->addWidget(more);
    }
    setVisible(!m_items.empty());
}

} // namespace ssl::widgets
