#pragma once

#include "sim/SimRealism.h"

#include <QWidget>

#include <map>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace ssl::widgets {

// The simulator dock: the built-in simulator's realism knobs (README
// "Realism knobs"), each with its unit and documented default, edited live.
// It only shows and asks: a change goes out as realismRequested() with the
// whole set; the owner passes it to the engine and answers with accept()
// (the set is in use) or refuse() (the message is shown, the last good
// values come back). With an external simulator as the source the knobs
// are disabled, their tooltips saying why.
class SimulatorPanel : public QWidget
{
    Q_OBJECT
public:
    enum class Knob {
        VisionDelay, VisionJitter, PositionNoise, MissRate, EdgeMissRate, EdgeWidth, CameraOverlap, FalseBalls,
        BlueDelay, BlueJitter, BlueLoss, YellowDelay, YellowJitter, YellowLoss,
        BallRolling, BallSliding, FloorBounce, WallBounce, KickNoise, DribblerStrength
    };
    enum class Target { BuiltIn, External, None };

    explicit SimulatorPanel(QWidget *parent = nullptr);

    // The values in use (shown as the last good ones).
    void accept(const sim::SimRealism &realism);
    // The engine refused the last request: say why, show the last good values.
    void refuse(const QString &message);
    const sim::SimRealism &realism() const { return m_good; }
    // Whose knobs these are: the built-in simulator (editable), an external
    // one (name: its source or sink spec; disabled), or none.
    void setTarget(Target target, const QString &name = {});
    Target target() const { return m_target; }

    // For tests.
    QDoubleSpinBox *spinBox(Knob knob) const { return m_spins.at(knob); }
    QComboBox *camerasBox() const { return m_cameras; }
    QLineEdit *cameraNoiseEdit() const { return m_cameraNoise; }
    QCheckBox *dribblerUnlimitedBox() const { return m_dribblerUnlimited; }
    QLabel *messageLabel() const { return m_message; }
    QLabel *targetLabel() const { return m_targetLabel; }

Q_SIGNALS:
    void realismRequested(const ssl::sim::SimRealism &realism);

private:
    QDoubleSpinBox *addSpin(Knob knob, double max, int decimals, double step, const QString &unit);
    void display(const sim::SimRealism &r); // into the editors, without signals
    void request();                      // the editors' values as one request
    void setEditorsEnabled(bool on, const QString &why);

    sim::SimRealism m_good;
    std::map<Knob, QDoubleSpinBox *> m_spins;
    QComboBox *m_cameras = nullptr;
    QLineEdit *m_cameraNoise = nullptr;
    QCheckBox *m_dribblerUnlimited = nullptr;
    QLabel *m_message = nullptr;
    QLabel *m_targetLabel = nullptr;
    QList<QWidget *> m_editors;
    Target m_target = Target::BuiltIn;
    QString m_targetName;
    bool m_showing = false;
    bool m_targetShown = false;
};

} // namespace ssl::widgets

Q_DECLARE_METATYPE(ssl::sim::SimRealism)
