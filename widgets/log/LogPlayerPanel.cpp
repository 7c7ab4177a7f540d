#include "widgets/log/LogPlayerPanel.h"

#include "net/LogPlayer.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QStyle>
#include <QVBoxLayout>

#include <cmath>

namespace ssl::widgets {

namespace {
constexpr int kTickMs = 20; // 50 Hz: smooth slider, cheap
const double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 10.0};
constexpr int kDefaultSpeedIndex = 3;

QString clock(double t_s)
{
    const int minutes = static_cast<int>(t_s / 60.0);
    return QStringLiteral("%1:%2").arg(minutes).arg(t_s - 60.0 * minutes, 4, 'f', 1, QLatin1Char('0'));
}
} // namespace

LogPlayerPanel::LogPlayerPanel(QWidget *parent)
    : QWidget(parent)
{
    m_play = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), tr("Play"));
    m_play->setCheckable(true);
    m_stepBack = new QPushButton(style()->standardIcon(QStyle::SP_MediaSkipBackward), tr("Back"));
    m_stepBack->setToolTip(tr("Previous vision frame"));
    m_stepForward = new QPushButton(style()->standardIcon(QStyle::SP_MediaSkipForward), tr("Step"));
    m_stepForward->setToolTip(tr("Next vision frame"));
    m_speed = new QComboBox;
    for (double s : kSpeeds)
        m_speed->addItem(QStringLiteral("%1×").arg(s), s);
    m_speed->setCurrentIndex(kDefaultSpeedIndex);
    m_speed->setToolTip(tr("Replay speed"));
    m_timeline = new QSlider(Qt::Horizontal);
    m_timeline->setRange(0, 0);
    m_time = new QLabel;
    m_time->setMinimumWidth(m_time->fontMetrics().horizontalAdvance(QStringLiteral("00:00.0 / 00:00.0")));
    m_referee = new QLabel;
    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_events = new QListWidget;
    m_events->setToolTip(tr("Referee commands: click to jump there"));

    // The timeline gets a row of its own: in a narrow dock it would be
    // squeezed to nothing next to the buttons.
    auto *transport = new QHBoxLayout;
    transport->addWidget(m_stepBack);
    transport->addWidget(m_play);
    transport->addWidget(m_stepForward);
    transport->addWidget(m_speed);
    transport->addStretch(1);
    transport->addWidget(m_time);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(transport);
    layout->addWidget(m_timeline);
    layout->addWidget(m_referee);
    layout->addWidget(new QLabel(tr("Referee events")));
    layout->addWidget(m_events, 1);
    layout->addWidget(m_status);

    connect(m_play, &QPushButton::clicked, this, [this] { togglePlay(); });
    connect(m_stepForward, &QPushButton::clicked, this, [this] {
        if (m_player && m_player->stepForward())
            refresh();
    });
    connect(m_stepBack, &QPushButton::clicked, this, [this] {
        if (m_player && m_player->stepBackward())
            refresh();
    });
    connect(m_speed, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
        if (m_player && i >= 0)
            m_player->setSpeed(m_speed->itemData(i).toDouble());
    });
    connect(m_timeline, &QSlider::valueChanged, this, &LogPlayerPanel::onSliderMoved);
    connect(m_events, &QListWidget::currentRowChanged, this, &LogPlayerPanel::onEventActivated);
    connect(&m_timer, &QTimer::timeout, this, [this] {
        const double elapsed = static_cast<double>(m_wall.restart()) / 1000.0;
        if (m_autoAdvance)
            tick(elapsed);
        else if (m_player && isVisible())
            refresh(); // the engine moves the player: follow it
    });
    m_timer.setInterval(kTickMs);
    setAutoAdvance(true);
    setPlayer(nullptr);
}

LogPlayerPanel::~LogPlayerPanel() = default;

void LogPlayerPanel::setAutoAdvance(bool on)
{
    m_autoAdvance = on;
    m_wall.start();
    m_timer.start();
}

void LogPlayerPanel::setPlayer(std::shared_ptr<net::LogPlayer> player)
{
    net::LogPlayer *raw = player.get();
    setPlayer(raw);
    m_keepAlive = std::move(player);
}

void LogPlayerPanel::setPlayer(net::LogPlayer *player)
{
    m_keepAlive.reset();
    m_player = player;
    const bool have = player != nullptr;
    for (QWidget *w : {static_cast<QWidget *>(m_play), static_cast<QWidget *>(m_stepBack),
                       static_cast<QWidget *>(m_stepForward), static_cast<QWidget *>(m_speed),
                       static_cast<QWidget *>(m_timeline)})
        w->setEnabled(have);
    m_updating = true;
    m_timeline->setRange(0, have ? static_cast<int>(std::lround(player->duration_s() * 1000.0)) : 0);
    m_timeline->setPageStep(5000);
    m_timeline->setSingleStep(100);
    m_updating = false;
    if (have) {
        m_player->setSpeed(m_speed->currentData().toDouble());
        QString status = tr("%1: %2 vision frames, %3 referee events")
                             .arg(player->sourceName())
                             .arg(player->visionFrames())
                             .arg(player->refereeEvents().size());
        if (!player->loadMessage().isEmpty())
            status += QStringLiteral("\n") + player->loadMessage();
        m_status->setText(status);
    } else {
        m_status->setText(tr("No log loaded"));
    }
    rebuildEvents();
    refresh();
}

void LogPlayerPanel::rebuildEvents()
{
    const QSignalBlocker block(m_events);
    m_events->clear();
    if (!m_player)
        return;
    for (const auto &e : m_player->refereeEvents())
        m_events->addItem(QStringLiteral("%1  %2  (%3)")
                              .arg(clock(e.time_s), net::RefereeState::commandName(e.state.command),
                                   net::RefereeState::stageName(e.state.stage)));
}

void LogPlayerPanel::togglePlay()
{
    if (!m_player)
        return;
    if (m_player->playing()) {
        m_player->pause();
    } else {
        if (m_player->atEnd())
            m_player->seek(0.0);
        m_player->play();
        m_wall.restart();
    }
    refresh();
}

void LogPlayerPanel::tick(double elapsedWall_s)
{
    if (!m_player)
        return;
    if (m_player->playing()) {
        m_player->advance(elapsedWall_s);
        refresh();
    }
}

void LogPlayerPanel::onSliderMoved(int value_ms)
{
    if (m_updating || !m_player)
        return;
    m_player->seek(value_ms / 1000.0);
    refresh();
}

void LogPlayerPanel::onEventActivated(int row)
{
    if (m_updating || !m_player || row < 0)
        return;
    if (m_player->seekToRefereeEvent(static_cast<size_t>(row)))
        refresh();
}

QString LogPlayerPanel::timeText() const
{
    return m_time->text();
}

QString LogPlayerPanel::refereeText() const
{
    return m_referee->text();
}

void LogPlayerPanel::refresh()
{
    m_updating = true;
    if (!m_player) {
        m_time->setText(QStringLiteral("–"));
        m_referee->setText(QString());
        m_play->setChecked(false);
        m_updating = false;
        return;
    }
    const double t = m_player->position_s();
    m_timeline->setValue(static_cast<int>(std::lround(t * 1000.0)));
    m_time->setText(QStringLiteral("%1 / %2").arg(clock(t), clock(m_player->duration_s())));
    const bool playing = m_player->playing();
    m_play->setChecked(playing);
    m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    m_play->setText(playing ? tr("Pause") : tr("Play"));
    if (auto s = m_player->refereeAt(t)) {
        QString text = QStringLiteral("<b>%1</b> &nbsp; %2 &nbsp; %3 %4 : %5 %6")
                           .arg(net::RefereeState::commandName(s->command), net::RefereeState::stageName(s->stage),
                                s->yellow.name.toHtmlEscaped().isEmpty() ? tr("Yellow") : s->yellow.name.toHtmlEscaped())
                           .arg(s->yellow.score)
                           .arg(s->blue.score)
                           .arg(s->blue.name.isEmpty() ? tr("Blue") : s->blue.name.toHtmlEscaped());
        if (s->stageTimeLeft_s)
            text += QStringLiteral(" &nbsp; %1 left").arg(clock(std::max(0.0, *s->stageTimeLeft_s)));
        m_referee->setText(text);
    } else {
        m_referee->setText(tr("No referee message yet"));
    }
    // Highlight the event in force without jumping (m_updating is set).
    const auto &events = m_player->refereeEvents();
    int current = -1;
    for (size_t i = 0; i < events.size() && events[i].time_s <= t; ++i)
        current = static_cast<int>(i);
    {
        const QSignalBlocker block(m_events);
        m_events->setCurrentRow(current);
    }
    m_updating = false;
    Q_EMIT positionChanged(t);
}

} // namespace ssl::widgets
