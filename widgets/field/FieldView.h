#pragma once

#include "loop/WorldSnapshot.h"

#include <QPointF>
#include <QSet>
#include <QTimer>
#include <QTransform>
#include <QWidget>

#include <optional>

class QPainter;

namespace ssl::widgets {

// The field as the engine sees it, to scale: lines, robots (id, heading,
// velocity, predicted position, target and planned path), the ball and its
// trail, and — when simulating — the true poses as faint outlines.
//
// Operating it:
//   click a robot           select it (click empty field: deselect)
//   click with a selection  send the robot there, keeping its heading
//   drag from a target      … and face the direction of the drag
//   drag a robot / the ball move it (simulator only)
//   wheel / right-drag      zoom at the cursor / pan; double-click: fit
//   W A S D, Q E            drive the selected robot by hand (robot frame)
//   draw mode               clicks add the points of a custom formation shape
// It repaints from the latest snapshot on its own timer and never waits for
// the engine.
class FieldView : public QWidget
{
    Q_OBJECT
public:
    explicit FieldView(QWidget *parent = nullptr);

    void setSnapshot(loop::WorldSnapshotPtr snapshot) { m_snapshot = std::move(snapshot); m_dirty = true; }
    loop::WorldSnapshotPtr snapshot() const { return m_snapshot; }
    std::optional<RobotId> selectedRobot() const { return m_selected; }
    void selectRobot(std::optional<RobotId> robot);
    // Extra markers drawn on top (formation previews …): points and the
    // lines from each robot to its point.
    struct Overlay
    {
        QColor color;
        std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> lines;
        std::vector<Eigen::Vector2d> points;
    };
    void setOverlays(std::vector<Overlay> overlays);
    // Drawing a custom formation shape: while on, left clicks add points,
    // Backspace removes the last, Escape clears them.
    void setDrawMode(bool on);
    bool drawMode() const { return m_drawMode; }
    const std::vector<Eigen::Vector2d> &drawnPoints() const { return m_drawn; }
    void clearDrawnPoints();
    // The motion planner's view: each robot's planned trajectory and
    // sub-destination, and the obstacles the selected robot (else every
    // planned one) was checked against.
    void setShowPlans(bool on);
    bool showPlans() const { return m_showPlans; }

    // Widget pixel ↔ field metres.
    QPointF toWidget(const Eigen::Vector2d &field) const;
    Eigen::Vector2d toField(const QPointF &widget) const;
    void fitField();
    double pixelsPerMetre() const { return m_scale; }
    // Robots with an alert: a red ring around their marker while `on` (the caller blinks it).
    void setFlashing(const std::vector<RobotId> &robots, bool on);
    const std::vector<RobotId> &flashing() const { return m_flashing; }
    bool flashOn() const { return m_flashOn; }
    // Bright hall: darker carpet, thicker white lines, black robot outlines, larger text.
    void setHighContrast(bool on);
    bool highContrast() const { return m_highContrast; }

Q_SIGNALS:
    void robotSelected(ssl::RobotId robot);
    void selectionCleared();
    void goToRequested(ssl::RobotId robot, double x_m, double y_m, std::optional<double> orientation_rad);
    void placeRobotRequested(ssl::RobotId robot, double x_m, double y_m, double orientation_rad);
    void placeBallRequested(double x_m, double y_m);
    void manualDriveRequested(ssl::RobotId robot, double vx_mps, double vy_mps, double omega_radps);
    void drawnPointsChanged(const std::vector<Eigen::Vector2d> &points);

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void keyReleaseEvent(QKeyEvent *event) override;
    void focusOutEvent(QFocusEvent *event) override;

private:
    enum class Drag { None, Pan, Robot, Ball, Target };
    std::optional<RobotId> robotAt(const QPointF &widget) const;
    bool ballAt(const QPointF &widget) const;
    void sendManualDrive();
    void paintPlans(QPainter &p, const loop::WorldSnapshot &s);
    FieldGeometry field() const;

    loop::WorldSnapshotPtr m_snapshot;
    bool m_dirty = true;
    QTimer m_repaint;
    QTimer m_manualTimer;
    double m_scale = 80.0;              // px per metre
    Eigen::Vector2d m_centre = Eigen::Vector2d::Zero(); // field point at the widget centre
    bool m_userZoomed = false;
    std::optional<RobotId> m_selected;
    Drag m_drag = Drag::None;
    QPointF m_pressPos;
    QPointF m_lastPos;
    std::optional<RobotId> m_dragRobot;
    Eigen::Vector2d m_dragTarget = Eigen::Vector2d::Zero();
    bool m_moved = false;
    QSet<int> m_keys;
    std::vector<Overlay> m_overlays;
    bool m_drawMode = false;
    bool m_showPlans = true;
    std::vector<Eigen::Vector2d> m_drawn;
    std::vector<RobotId> m_flashing;
    bool m_flashOn = false;
    bool m_highContrast = false;
};

} // namespace ssl::widgets

Q_DECLARE_METATYPE(std::optional<double>)
