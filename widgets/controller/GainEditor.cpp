#include "widgets/controller/GainEditor.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>

#include <algorithm>
#include <cmath>

namespace ssl::widgets {

GainEditor::GainEditor(const QString &name, QWidget *parent)
    : QWidget(parent)
    , m_label(new QLabel(name, this))
    , m_spin(new QDoubleSpinBox(this))
    , m_slider(new QSlider(Qt::Horizontal, this))
{
    auto *layout = new QGridLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_label, 0, 0);
    layout->addWidget(m_spin, 0, 1);
    layout->addWidget(m_slider, 1, 0, 1, 2);
    m_spin->setKeyboardTracking(false);
    m_spin->setAccelerated(true);
    m_spin->setMinimumWidth(110);
    m_slider->setRange(0, kSliderSteps);

    connect(m_spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
        syncSlider();
        Q_EMIT valueChanged(v);
    });
    connect(m_slider, &QSlider::valueChanged, this, [this](int position) {
        const double v = m_min + (m_max - m_min) * position / kSliderSteps;
        const QSignalBlocker block(m_spin);
        m_spin->setValue(v);
        Q_EMIT valueChanged(m_spin->value());
    });
}

double GainEditor::value() const
{
    return m_spin->value();
}

void GainEditor::setValue(double v)
{
    const QSignalBlocker block(m_spin);
    m_spin->setValue(v);
    syncSlider();
}

void GainEditor::setRange(double min, double max, int decimals)
{
    m_min = min;
    m_max = max;
    const QSignalBlocker block(m_spin);
    m_spin->setDecimals(decimals);
    // The spin box accepts values far beyond the slider's range, so a gain
    // outside the plotted region can still be typed in.
    const double span = max - min;
    m_spin->setRange(-1e7, 1e7);
    m_spin->setSingleStep(span / 200.0);
    syncSlider();
}

void GainEditor::setName(const QString &name)
{
    m_label->setText(name);
}

void GainEditor::syncSlider()
{
    const QSignalBlocker block(m_slider);
    const double f = m_max > m_min ? (m_spin->value() - m_min) / (m_max - m_min) : 0.0;
    m_slider->setValue(static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSliderSteps)));
}

} // namespace ssl::widgets
