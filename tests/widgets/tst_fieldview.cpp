// The field view: coordinate mapping, click-to-send, drag-to-place, manual
// drive keys, and a picture that shows the robots.
#include "widgets/field/FieldView.h"

#include <QSignalSpy>
#include <QtTest>

using namespace ssl;

namespace {
loop::WorldSnapshotPtr snapshot(bool simulated)
{
    auto s = std::make_shared<loop::WorldSnapshot>();
    s->field = FieldGeometry::thesis();
    s->simulated = simulated;
    for (int i = 0; i < 2; ++i) {
        loop::RobotStatus r;
        r.robot = {Team::Blue, i};
        tracking::TrackedRobot t;
        t.robot = r.robot;
        t.position_m = {-1.0 + 2.0 * i, 0.5};
        t.orientation_rad = 0.3;
        t.visible = true;
        r.tracked = t;
        s->tracked.robots.push_back(t);
        s->robots.push_back(r);
    }
    tracking::TrackedBall b;
    b.position_m = {0.0, -0.5};
    b.visible = true;
    s->tracked.ball = b;
    return s;
}
// QTest::mouseMove does not deliver a move with a button held on every
// platform; send the event the way a dragging mouse does.
void dragTo(QWidget *w, const QPoint &p)
{
    QMouseEvent e(QEvent::MouseMove, p, w->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
}
} // namespace

class TestFieldView : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void mapsFieldToPixelsBothWays()
    {
        widgets::FieldView v;
        v.resize(800, 600);
        v.setSnapshot(snapshot(false));
        v.fitField();
        const Eigen::Vector2d p(1.25, -0.75);
        QVERIFY((v.toField(v.toWidget(p)) - p).norm() < 1e-9);
        // +y of the field is up on the screen.
        QVERIFY(v.toWidget({0, 1}).y() < v.toWidget({0, 0}).y());
        // The whole field between the walls fits.
        const FieldGeometry f = FieldGeometry::thesis();
        QVERIFY(v.toWidget({-f.wallX(), 0}).x() >= 0 && v.toWidget({f.wallX(), 0}).x() <= 800);
    }

    void clickRobotThenFieldSendsIt()
    {
        widgets::FieldView v;
        v.resize(800, 600);
        v.show();
        v.setSnapshot(snapshot(false));
        v.fitField();
        QSignalSpy go(&v, &widgets::FieldView::goToRequested);
        QSignalSpy selected(&v, &widgets::FieldView::robotSelected);
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.toWidget({1.0, 0.5}).toPoint());
        QCOMPARE(selected.count(), 1);
        QCOMPARE(selected[0][0].value<RobotId>().id, 1);
        const QPoint target = v.toWidget({2.0, -1.0}).toPoint();
        QTest::mouseClick(&v, Qt::LeftButton, {}, target);
        QCOMPARE(go.count(), 1);
        QCOMPARE(go[0][0].value<RobotId>().id, 1);
        QVERIFY(std::abs(go[0][1].toDouble() - 2.0) < 2.0 / v.pixelsPerMetre());
        QVERIFY(std::abs(go[0][2].toDouble() + 1.0) < 2.0 / v.pixelsPerMetre());
        QVERIFY(!go[0][3].value<std::optional<double>>());
        // Drag from the target: heading along the drag (+y: 90°).
        QTest::mousePress(&v, Qt::LeftButton, {}, target);
        dragTo(&v, target + QPoint(0, -40));
        QTest::mouseRelease(&v, Qt::LeftButton, {}, target + QPoint(0, -40));
        QCOMPARE(go.count(), 2);
        const auto heading = go[1][3].value<std::optional<double>>();
        QVERIFY(heading && std::abs(*heading - M_PI / 2) < 0.05);
    }

    void draggingMovesRobotsOnlyInTheSimulator()
    {
        for (bool simulated : {false, true}) {
            widgets::FieldView v;
            v.resize(800, 600);
            v.show();
            v.setSnapshot(snapshot(simulated));
            v.fitField();
            QSignalSpy place(&v, &widgets::FieldView::placeRobotRequested);
            QSignalSpy ball(&v, &widgets::FieldView::placeBallRequested);
            const QPoint from = v.toWidget({-1.0, 0.5}).toPoint();
            QTest::mousePress(&v, Qt::LeftButton, {}, from);
            dragTo(&v, from + QPoint(30, 0));
            dragTo(&v, from + QPoint(60, 0));
            QTest::mouseRelease(&v, Qt::LeftButton, {}, from + QPoint(60, 0));
            QCOMPARE(place.count() > 0, simulated);
            if (simulated) {
                const auto last = place.last();
                QVERIFY(std::abs(last[1].toDouble() - (-1.0 + 60.0 / v.pixelsPerMetre())) < 0.03);
                QVERIFY(std::abs(last[3].toDouble() - 0.3) < 1e-9); // heading kept
            }
            const QPoint b = v.toWidget({0.0, -0.5}).toPoint();
            QTest::mousePress(&v, Qt::LeftButton, {}, b);
            dragTo(&v, b + QPoint(0, 30));
            QTest::mouseRelease(&v, Qt::LeftButton, {}, b + QPoint(0, 30));
            QCOMPARE(ball.count() > 0, simulated);
        }
    }

    void keysDriveTheSelectedRobot()
    {
        widgets::FieldView v;
        v.resize(800, 600);
        v.show();
        v.setSnapshot(snapshot(false));
        v.fitField();
        QSignalSpy drive(&v, &widgets::FieldView::manualDriveRequested);
        QTest::keyPress(&v, Qt::Key_W);
        QCOMPARE(drive.count(), 0); // nothing selected
        v.selectRobot(RobotId{Team::Blue, 0});
        QTest::keyPress(&v, Qt::Key_W);
        QTest::keyPress(&v, Qt::Key_Q);
        QVERIFY(drive.count() >= 1);
        QTRY_VERIFY(drive.count() >= 3); // repeated while held
        const auto held = drive.last();
        QVERIFY(held[1].toDouble() > 0.5 && held[3].toDouble() > 1.0);
        QTest::keyRelease(&v, Qt::Key_W);
        QTest::keyRelease(&v, Qt::Key_Q);
        const auto released = drive.last();
        QCOMPARE(released[1].toDouble(), 0.0);
        QCOMPARE(released[3].toDouble(), 0.0);
    }

    void drawModeCollectsAShape()
    {
        widgets::FieldView v;
        v.resize(800, 600);
        v.show();
        v.setSnapshot(snapshot(false));
        v.fitField();
        QSignalSpy drawn(&v, &widgets::FieldView::drawnPointsChanged);
        QSignalSpy selected(&v, &widgets::FieldView::robotSelected);
        v.setDrawMode(true);
        for (const Eigen::Vector2d &p : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(-1.0, 0.5)})
            QTest::mouseClick(&v, Qt::LeftButton, {}, v.toWidget(p).toPoint());
        QCOMPARE(selected.count(), 0); // clicking on a robot in draw mode adds a point, no selection
        QCOMPARE(v.drawnPoints().size(), size_t(4));
        QVERIFY((v.drawnPoints()[1] - Eigen::Vector2d(1, 0)).norm() < 2.0 / v.pixelsPerMetre());
        QTest::keyClick(&v, Qt::Key_Backspace);
        QCOMPARE(v.drawnPoints().size(), size_t(3));
        QTest::keyClick(&v, Qt::Key_Escape);
        QVERIFY(v.drawnPoints().empty());
        QCOMPARE(drawn.count(), 6);
    }

    void paintsRobotsInTeamColours()
    {
        widgets::FieldView v;
        v.resize(800, 600);
        v.setSnapshot(snapshot(true));
        v.fitField();
        const QImage img = v.grab().toImage();
        const QColor c = img.pixelColor(v.toWidget({-1.0, 0.5}).toPoint() + QPoint(0, 4));
        QVERIFY2(c.blue() > 150 && c.red() < 120, qPrintable(c.name())); // blue robot body
        const QColor ball = img.pixelColor(v.toWidget({0.0, -0.5}).toPoint());
        QVERIFY2(ball.red() > 200 && ball.green() > 80 && ball.blue() < 80, qPrintable(ball.name()));
        const QColor carpet = img.pixelColor(v.toWidget({2.0, 1.5}).toPoint());
        QVERIFY(carpet.green() > carpet.red() && carpet.green() > carpet.blue());
        if (qEnvironmentVariableIsSet("SSL_SCREENSHOT_DIR"))
            img.save(qEnvironmentVariable("SSL_SCREENSHOT_DIR") + "/field-view.png");
    }

    void drawsTheKeepOutCircleUnderStop()
    {
        // The ball at (0, −0.5); the 0.5 m circle crosses the x axis below
        // the ball at (0, −1.0) and passes (±0.5, −0.5). Dashed: sample a
        // few pixels on the circle and find the STOP colour on some of them.
        auto stopped = std::make_shared<loop::WorldSnapshot>(*snapshot(true));
        stopped->mode = loop::GameMode::Stopped;
        stopped->ballKeepOut_m = 0.5;
        widgets::FieldView v;
        v.resize(800, 600);
        v.setSnapshot(stopped);
        v.fitField();
        const auto countCirclePixels = [&](const QImage &img) {
            int yellow = 0;
            for (int k = 0; k < 72; ++k) {
                const double a = 2.0 * M_PI * k / 72.0;
                const QPoint px = v.toWidget(Eigen::Vector2d(0.5 * std::cos(a), -0.5 + 0.5 * std::sin(a))).toPoint();
                const QColor c = img.pixelColor(px);
                if (c.red() > 200 && c.green() > 160 && c.blue() < 100)
                    ++yellow;
            }
            return yellow;
        };
        const QImage img = v.grab().toImage();
        const int onCircle = countCirclePixels(img);
        // Inside the circle the carpet is tinted but still green; outside untouched.
        const QColor inside = img.pixelColor(v.toWidget({0.25, -0.5}).toPoint());
        QVERIFY2(inside.green() > inside.blue(), qPrintable(inside.name()));
        if (qEnvironmentVariableIsSet("SSL_SCREENSHOT_DIR"))
            img.save(qEnvironmentVariable("SSL_SCREENSHOT_DIR") + "/field-view-stop.png");
        QVERIFY2(onCircle >= 20 && onCircle < 72, QByteArray::number(onCircle)); // dashed: some, not all
        // Running: no circle.
        v.setSnapshot(snapshot(true));
        QCOMPARE(countCirclePixels(v.grab().toImage()), 0);
    }
};

QTEST_MAIN(TestFieldView)
#include "tst_fieldview.moc"
