#pragma once

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace ssl::widgets {

// A gain edited by spin box (exact values) and slider (sweeping over a range).
class GainEditor : public QWidget
{
    Q_OBJECT
public:
    explicit GainEditor(const QString &name, QWidget *parent = nullptr);

    double value() const;
    void setValue(double v);   // no valueChanged while setting
    void setRange(double min, double max, int decimals);
    void setName(const QString &name);
    QDoubleSpinBox *spinBox() const { return m_spin; }
    QSlider *slider() const { return m_slider; }

Q_SIGNALS:
    void valueChanged(double value);

private:
    void syncSlider();
    static constexpr int kSliderSteps = 1000;
    QLabel *m_label;
    QDoubleSpinBox *m_spin;
    QSlider *m_slider;
    double m_min = 0.0, m_max = 1.0;
};

} // namespace ssl::widgets
