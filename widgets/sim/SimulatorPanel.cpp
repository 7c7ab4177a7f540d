#include "widgets/sim/SimulatorPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace ssl::widgets {

namespace {
constexpr double kMs = 1e3;  // shown in ms, kept in s
constexpr double kMm = 1e3;  // shown in mm, kept in m
constexpr int kCameraCounts[] = {1, 2, 4};

QLabel *defaultLabel(const QString &text)
{
    auto *l = new QLabel(QObject::tr("default %1").arg(text));
    // Greyed as secondary text, readable in either contrast.
    QPalette p = l->palette();
    p.setColor(QPalette::WindowText, p.color(QPalette::Disabled, QPalette::WindowText));
    l->setPalette(p);
    return l;
}

QString number(double v)
{
    return QString::number(v, 'g', 4);
}

QString cameraNoiseText(const std::vector<double> &sigmas_m)
{
    QStringList parts;
    for (double s : sigmas_m)
        parts << number(s * kMm);
    return parts.join(QStringLiteral(", "));
}
} // namespace

SimulatorPanel::SimulatorPanel(QWidget *parent)
    : QWidget(parent)
{
    const sim::SimRealism d; // the documented defaults
    auto *layout = new QVBoxLayout(this);
    m_targetLabel = new QLabel;
    m_targetLabel->setWordWrap(true);
    layout->addWidget(m_targetLabel);

    // Rows of name | editor | default in each group.
    auto row = [](QGridLayout *g, const QString &name, QWidget *editor, const QString &def, const QString &tip) {
        const int r = g->rowCount();
        auto *label = new QLabel(name);
        label->setToolTip(tip);
        editor->setToolTip(tip);
        g->addWidget(label, r, 0);
        g->addWidget(editor, r, 1);
        g->addWidget(defaultLabel(def), r, 2);
    };
    auto group = [&](const QString &title) {
        auto *box = new QGroupBox(title);
        auto *g = new QGridLayout(box);
        g->setColumnStretch(1, 1);
        layout->addWidget(box);
        return g;
    };

    QGridLayout *vision = group(tr("Vision (SSL-Vision as the station sees it)"));
    m_cameras = new QComboBox;
    for (int n : kCameraCounts)
        m_cameras->addItem(QString::number(n), n);
    m_editors << m_cameras;
    row(vision, tr("cameras"), m_cameras, QStringLiteral("1"), tr("Simulated cameras: the field whole, in halves or in quadrants; one frame each"));
    row(vision, tr("camera overlap"), addSpin(Knob::CameraOverlap, sim::SimRealism::kMaxWidth_m * kMm, 0, 50, tr("mm")),
        tr("%1 mm").arg(d.visionRealism.overlap_m * kMm), tr("Each camera sees this far past its part of the field"));
    row(vision, tr("delay"), addSpin(Knob::VisionDelay, sim::SimRealism::kMaxDelay_s * kMs, 1, 5, tr("ms")),
        tr("%1 ms").arg(d.vision.latency_s * kMs), tr("Capture → sent: how old a frame is when the station gets it"));
    row(vision, tr("jitter (±)"), addSpin(Knob::VisionJitter, sim::SimRealism::kMaxDelay_s * kMs, 1, 1, tr("ms")),
        tr("%1 ms").arg(d.visionRealism.jitter_s * kMs), tr("Uniform ± on the vision delay"));
    row(vision, tr("position noise σ"), addSpin(Knob::PositionNoise, sim::SimRealism::kMaxNoise_m * kMm, 1, 0.5, tr("mm")),
        tr("%1 mm").arg(d.vision.position_m * kMm), tr("σ of every detected position, all cameras"));
    m_cameraNoise = new QLineEdit;
    m_cameraNoise->setPlaceholderText(tr("e.g. 2, 6"));
    m_editors << m_cameraNoise;
    row(vision, tr("noise σ per camera [mm]"), m_cameraNoise, tr("as above"), tr("σ per camera id in mm, comma separated"));
    row(vision, tr("miss rate"), addSpin(Knob::MissRate, 1.0, 3, 0.05, {}), number(d.vision.missProbability),
        tr("Probability an object is not detected in a frame [0–1]"));
    row(vision, tr("edge miss rate"), addSpin(Knob::EdgeMissRate, 1.0, 3, 0.05, {}), number(d.visionRealism.edgeMissProbability),
        tr("Extra miss probability near a camera's image edge [0–1]"));
    row(vision, tr("edge band"), addSpin(Knob::EdgeWidth, sim::SimRealism::kMaxWidth_m * kMm, 0, 50, tr("mm")),
        tr("%1 mm").arg(d.visionRealism.edgeWidth_m * kMm), tr("Width of the image edge band the edge miss rate applies in"));
    row(vision, tr("false balls"), addSpin(Knob::FalseBalls, sim::SimRealism::kMaxFalseBalls_hz, 1, 1, tr("/s")),
        tr("%1 /s").arg(d.visionRealism.falseBallRate_hz), tr("False ball detections per camera per second, anywhere in its view"));

    auto *commandsBox = new QGroupBox(tr("Commands (per team, before the radio)"));
    auto *commands = new QGridLayout(commandsBox);
    layout->addWidget(commandsBox);
    commands->addWidget(new QLabel(tr("blue")), 0, 1);
    commands->addWidget(new QLabel(tr("yellow")), 0, 2);
    auto teamRow = [&](const QString &name, Knob blue, Knob yellow, double max, int decimals, double step,
                       const QString &unit, const QString &def, const QString &tip) {
        const int r = commands->rowCount();
        auto *label = new QLabel(name);
        label->setToolTip(tip);
        commands->addWidget(label, r, 0);
        commands->addWidget(addSpin(blue, max, decimals, step, unit), r, 1);
        commands->addWidget(addSpin(yellow, max, decimals, step, unit), r, 2);
        commands->addWidget(defaultLabel(def), r, 3);
        m_spins.at(blue)->setToolTip(tip);
        m_spins.at(yellow)->setToolTip(tip);
    };
    teamRow(tr("delay"), Knob::BlueDelay, Knob::YellowDelay, sim::SimRealism::kMaxDelay_s * kMs, 1, 5, tr("ms"),
            tr("%1 ms").arg(d.blueLink.delay_s * kMs), tr("Each batch of the team's commands arrives this much later"));
    teamRow(tr("jitter (±)"), Knob::BlueJitter, Knob::YellowJitter, sim::SimRealism::kMaxDelay_s * kMs, 1, 1, tr("ms"),
            tr("%1 ms").arg(d.blueLink.jitter_s * kMs), tr("Uniform ± on the command delay (a link never reorders)"));
    teamRow(tr("loss"), Knob::BlueLoss, Knob::YellowLoss, 1.0, 3, 0.05, {}, number(d.blueLink.loss),
            tr("Probability a batch of the team's commands is lost [0–1]"));
    commands->setColumnStretch(1, 1);
    commands->setColumnStretch(2, 1);

    QGridLayout *ball = group(tr("Ball"));
    row(ball, tr("rolling deceleration"), addSpin(Knob::BallRolling, sim::SimRealism::kMaxRollingDeceleration_mps2, 2, 0.05, tr("m/s²")),
        tr("%1 m/s²").arg(d.ball.rollingDeceleration_mps2), tr("Rolling friction μr g: a rolling ball stops after v²/2a"));
    row(ball, tr("sliding deceleration"), addSpin(Knob::BallSliding, sim::SimRealism::kMaxSlidingDeceleration_mps2, 2, 0.25, tr("m/s²")),
        tr("%1 m/s²").arg(d.ball.slidingDeceleration_mps2),
        tr("Kinetic friction μs g after a kick, until the ball rolls at 5/7 of its kick speed (0: no sliding)"));
    row(ball, tr("floor bounce"), addSpin(Knob::FloorBounce, 1.0, 2, 0.05, {}), number(d.ball.floorRestitution),
        tr("Restitution of a chipped ball on the floor [0–1]"));
    row(ball, tr("wall bounce"), addSpin(Knob::WallBounce, 1.0, 2, 0.05, {}), number(d.ball.wallRestitution),
        tr("Restitution of the ball on the field walls [0–1]"));

    QGridLayout *robots = group(tr("Robots"));
    row(robots, tr("kick speed noise σ"), addSpin(Knob::KickNoise, sim::SimRealism::kMaxKickNoise_mps, 2, 0.05, tr("m/s")),
        tr("%1 m/s").arg(d.kickSpeedNoise_mps), tr("σ of the kicked ball's speed"));
    auto *dribbler = new QWidget;
    auto *dl = new QHBoxLayout(dribbler);
    dl->setContentsMargins(0, 0, 0, 0);
    dl->addWidget(addSpin(Knob::DribblerStrength, sim::SimRealism::kMaxDribbler_mps2, 1, 1, tr("m/s²")), 1);
    m_dribblerUnlimited = new QCheckBox(tr("glued"));
    m_editors << m_dribblerUnlimited;
    dl->addWidget(m_dribblerUnlimited);
    row(robots, tr("dribbler strength"), dribbler, tr("glued"),
        tr("The largest acceleration the dribbler gives a held ball; a robot accelerating harder leaves it behind"));

    m_message = new QLabel;
    m_message->setWordWrap(true);
    m_message->setStyleSheet(QStringLiteral("color: #c62828;"));
    m_message->hide();
    layout->addWidget(m_message);
    layout->addStretch(1);

    for (auto &[knob, spin] : m_spins)
        connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { request(); });
    connect(m_cameras, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { request(); });
    connect(m_cameraNoise, &QLineEdit::editingFinished, this, [this] { request(); });
    connect(m_dribblerUnlimited, &QCheckBox::toggled, this, [this](bool glued) {
        m_spins.at(Knob::DribblerStrength)->setEnabled(!glued && m_target == Target::BuiltIn);
        request();
    });
    display(m_good);
    setTarget(Target::BuiltIn);
}

QDoubleSpinBox *SimulatorPanel::addSpin(Knob knob, double max, int decimals, double step, const QString &unit)
{
    auto *s = new QDoubleSpinBox;
    s->setRange(0.0, max);
    s->setDecimals(decimals);
    s->setSingleStep(step);
    s->setKeyboardTracking(false); // a typed value goes out on Enter or focus-out, not per key
    if (!unit.isEmpty())
        s->setSuffix(QLatin1Char(' ') + unit);
    s->setAccelerated(true);
    m_spins[knob] = s;
    m_editors << s;
    return s;
}

void SimulatorPanel::display(const sim::SimRealism &r)
{
    m_showing = true;
    auto set = [this](Knob k, double v) { m_spins.at(k)->setValue(v); };
    m_cameras->setCurrentIndex(std::max(0, m_cameras->findData(r.visionRealism.cameras)));
    set(Knob::CameraOverlap, r.visionRealism.overlap_m * kMm);
    set(Knob::VisionDelay, r.vision.latency_s * kMs);
    set(Knob::VisionJitter, r.visionRealism.jitter_s * kMs);
    set(Knob::PositionNoise, r.vision.position_m * kMm);
    m_cameraNoise->setText(cameraNoiseText(r.visionRealism.cameraNoise_m));
    set(Knob::MissRate, r.vision.missProbability);
    set(Knob::EdgeMissRate, r.visionRealism.edgeMissProbability);
    set(Knob::EdgeWidth, r.visionRealism.edgeWidth_m * kMm);
    set(Knob::FalseBalls, r.visionRealism.falseBallRate_hz);
    set(Knob::BlueDelay, r.blueLink.delay_s * kMs);
    set(Knob::BlueJitter, r.blueLink.jitter_s * kMs);
    set(Knob::BlueLoss, r.blueLink.loss);
    set(Knob::YellowDelay, r.yellowLink.delay_s * kMs);
    set(Knob::YellowJitter, r.yellowLink.jitter_s * kMs);
    set(Knob::YellowLoss, r.yellowLink.loss);
    set(Knob::BallRolling, r.ball.rollingDeceleration_mps2);
    set(Knob::BallSliding, r.ball.slidingDeceleration_mps2);
    set(Knob::FloorBounce, r.ball.floorRestitution);
    set(Knob::WallBounce, r.ball.wallRestitution);
    set(Knob::KickNoise, r.kickSpeedNoise_mps);
    const bool glued = std::isinf(r.dribblerMaxAcceleration_mps2);
    m_dribblerUnlimited->setChecked(glued);
    set(Knob::DribblerStrength, glued ? 0.0 : r.dribblerMaxAcceleration_mps2);
    m_spins.at(Knob::DribblerStrength)->setEnabled(!glued && m_target == Target::BuiltIn);
    m_showing = false;
}

void SimulatorPanel::request()
{
    if (m_showing || m_target != Target::BuiltIn)
        return;
    auto get = [this](Knob k) { return m_spins.at(k)->value(); };
    sim::SimRealism r = m_good;
    r.visionRealism.cameras = m_cameras->currentData().toInt();
    r.visionRealism.overlap_m = get(Knob::CameraOverlap) / kMm;
    r.vision.latency_s = get(Knob::VisionDelay) / kMs;
    r.visionRealism.jitter_s = get(Knob::VisionJitter) / kMs;
    r.vision.position_m = get(Knob::PositionNoise) / kMm;
    r.visionRealism.cameraNoise_m.clear();
    const QString text = m_cameraNoise->text().trimmed();
    if (!text.isEmpty()) {
        for (const QString &part : text.split(QLatin1Char(','))) {
            bool ok = false;
            const double v = part.trimmed().toDouble(&ok);
            if (!ok) {
                refuse(tr("noise σ per camera: \"%1\" is not a list of numbers in mm (e.g. 2, 6)").arg(text));
                return;
            }
            r.visionRealism.cameraNoise_m.push_back(v / kMm);
        }
    }
    r.vision.missProbability = get(Knob::MissRate);
    r.visionRealism.edgeMissProbability = get(Knob::EdgeMissRate);
    r.visionRealism.edgeWidth_m = get(Knob::EdgeWidth) / kMm;
    r.visionRealism.falseBallRate_hz = get(Knob::FalseBalls);
    r.blueLink.delay_s = get(Knob::BlueDelay) / kMs;
    r.blueLink.jitter_s = get(Knob::BlueJitter) / kMs;
    r.blueLink.loss = get(Knob::BlueLoss);
    r.yellowLink.delay_s = get(Knob::YellowDelay) / kMs;
    r.yellowLink.jitter_s = get(Knob::YellowJitter) / kMs;
    r.yellowLink.loss = get(Knob::YellowLoss);
    r.ball.rollingDeceleration_mps2 = get(Knob::BallRolling);
    r.ball.slidingDeceleration_mps2 = get(Knob::BallSliding);
    r.ball.floorRestitution = get(Knob::FloorBounce);
    r.ball.wallRestitution = get(Knob::WallBounce);
    r.kickSpeedNoise_mps = get(Knob::KickNoise);
    r.dribblerMaxAcceleration_mps2 =
        m_dribblerUnlimited->isChecked() ? std::numeric_limits<double>::infinity() : get(Knob::DribblerStrength);
    Q_EMIT realismRequested(r);
}

void SimulatorPanel::accept(const sim::SimRealism &realism)
{
    m_good = realism;
    m_message->hide();
    display(m_good);
}

void SimulatorPanel::refuse(const QString &message)
{
    m_message->setText(tr("Refused: %1. The last good values stay.").arg(message));
    m_message->show();
    display(m_good);
}

void SimulatorPanel::setEditorsEnabled(bool on, const QString &why)
{
    for (QWidget *w : m_editors) {
        w->setEnabled(on);
        // The knob's own tooltip is kept in a property while the reason shows.
        if (!on) {
            if (!w->property("knobTip").isValid())
                w->setProperty("knobTip", w->toolTip());
            w->setToolTip(why);
        } else if (w->property("knobTip").isValid()) {
            w->setToolTip(w->property("knobTip").toString());
            w->setProperty("knobTip", QVariant());
        }
    }
}

void SimulatorPanel::setTarget(Target target, const QString &name)
{
    if (m_targetShown && target == m_target && name == m_targetName)
        return; // called with every snapshot while the dock is open
    m_targetShown = true;
    m_target = target;
    m_targetName = name;
    switch (target) {
    case Target::BuiltIn:
        m_targetLabel->setText(tr("The built-in simulator: changes apply from its next step and stay over a reset."));
        setEditorsEnabled(true, {});
        break;
    case Target::External: {
        const QString why = tr("Only the built-in simulator has this knob: the simulator here is external (%1); "
                               "set its realism on its side (grSim's settings, ER-Force's realism config).")
                                .arg(name);
        m_targetLabel->setText(tr("External simulator (%1): its realism is its own.").arg(name));
        setEditorsEnabled(false, why);
        break;
    }
    case Target::None:
        m_targetLabel->setText(tr("No simulator: the station runs on %1.").arg(name.isEmpty() ? tr("a live source") : name));
        setEditorsEnabled(false, tr("No simulator to configure: the source is %1.").arg(name.isEmpty() ? tr("live") : name));
        break;
    }
    m_spins.at(Knob::DribblerStrength)->setEnabled(target == Target::BuiltIn && !m_dribblerUnlimited->isChecked());
}

} // namespace ssl::widgets
