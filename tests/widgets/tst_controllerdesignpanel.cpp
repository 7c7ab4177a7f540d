#include "widgets/controller/ControllerDesignPanel.h"
#include "widgets/controller/GainEditor.h"
#include "widgets/plots/PlotBase.h"
#include "widgets/plots/PoleZeroPlot.h"
#include "widgets/plots/StabilityRegionPlot.h"

#include <qwt_plot_canvas.h>

#include <QImage>
#include <QLabel>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace ssl::widgets;
using ssl::lti::WheelMotorConfig;

namespace {

// Analytic step of (c1 s + c0)/(s² + 2σ s + ω0²) (complex poles).
double secondOrderStep(double c1, double c0, double twoSigma, double w0sq, double t)
{
    const double sigma = twoSigma / 2.0, wd = std::sqrt(w0sq - sigma * sigma);
    const double e = std::exp(-sigma * t);
    return c0 / w0sq * (1.0 - e * (std::cos(wd * t) + sigma / wd * std::sin(wd * t))) + c1 / wd * e * std::sin(wd * t);
}

QPoint canvasPixel(PlotBase *plot, double x, double y)
{
    return {static_cast<int>(std::lround(plot->transform(QwtPlot::xBottom, x))),
            static_cast<int>(std::lround(plot->transform(QwtPlot::yLeft, y)))};
}

} // namespace

class TestControllerDesignPanel : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void init()
    {
        m_panel = std::make_unique<ControllerDesignPanel>();
        m_panel->resize(1400, 900);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
    }
    void cleanup() { m_panel.reset(); }

    void defaultDesignIsShownStable()
    {
        QVERIFY(m_panel->currentGainsStable());
        QVERIFY(m_panel->regionPlot()->markerShownStable());
        QCOMPARE(m_panel->regionPlot()->marker(), QPointF(2.0, 105.0));
        QVERIFY(m_panel->regionPlot()->shadedStable(2.0, 105.0));
        QCOMPARE(m_panel->metricsTable()->rowCount(), 3);
    }

    void plottedStepIsTheClosedLoopResponse()
    {
        // Ideal loop (no actuator), Kp = 3, Ki = 110: compare the drawn curve with the
        // analytic response of H(s) = a(Kp s + Ki)/(s² + (a Kp + b)s + a Ki).
        WheelMotorConfig c;
        c.includeActuator = false;
        m_panel->setConfig(c);
        m_panel->setGains(3.0, 110.0);
        const double a = 0.9 / 0.0465, b = 1.0 / 0.0465;
        const QVector<QPointF> curve = m_panel->stepPlot()->curveSamples("PI closed loop (linear)");
        QVERIFY(curve.size() > 1000);
        QCOMPARE(curve.last().x(), 300.0); // milliseconds on the axis
        for (int i = 0; i < curve.size(); i += 111) {
            const double t = curve[i].x() / 1e3;
            QVERIFY2(std::abs(curve[i].y() - 200.0 * secondOrderStep(a * 3.0, a * 110.0, a * 3.0 + b, a * 110.0, t)) < 1e-6,
                     qPrintable(QString("t = %1 ms").arg(curve[i].x())));
        }
        // The open-loop curve heads for K·200 = 180 Hz: 180 (1 − e^{−0.3/τ}) at the end.
        QVERIFY(std::abs(m_panel->stepPlot()->curveSamples("open loop").last().y() - 180.0 * (1.0 - std::exp(-0.3 / 0.0465))) < 1e-6);
    }

    void gainsOutsideTheRegionAreShownUnstable()
    {
        m_panel->setGains(0.5, 20000.0); // Routh: Ki < 4468 + 4021.5·0.5 = 6479
        QVERIFY(!m_panel->currentGainsStable());
        QVERIFY(!m_panel->regionPlot()->markerShownStable());
        // A point inside the plotted range, beyond the bound 4468 + 4021.5·(−0.5) = 2458:
        m_panel->setGains(-0.5, 3000.0);
        QVERIFY(!m_panel->currentGainsStable());
        QVERIFY(!m_panel->regionPlot()->markerShownStable());
        QVERIFY(!m_panel->regionPlot()->shadedStable(-0.5, 3000.0));
        bool verdict = false;
        for (QLabel *l : m_panel->findChildren<QLabel *>())
            verdict = verdict || l->text().contains("UNSTABLE");
        QVERIFY(verdict);
        // Just inside the bound: stable again.
        m_panel->setGains(0.5, 6000.0);
        QVERIFY(m_panel->currentGainsStable());
        QVERIFY(m_panel->regionPlot()->shadedStable(0.5, 6000.0));
    }

    void draggingTheMarkerChangesTheGains()
    {
        StabilityRegionPlot *plot = m_panel->regionPlot();
        const auto before = m_panel->stepPlot()->curveSamples("PI closed loop (linear)");
        const QPoint start = canvasPixel(plot, 2.0, 105.0);
        const QPoint end = canvasPixel(plot, 6.0, 3000.0);
        QTest::mousePress(plot->canvas(), Qt::LeftButton, {}, start);
        QMouseEvent move(QEvent::MouseMove, end, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(plot->canvas(), &move);
        QTest::mouseRelease(plot->canvas(), Qt::LeftButton, {}, end);
        // Within one pixel of where the mouse let go.
        const double perPixelX = (plot->invTransform(QwtPlot::xBottom, end.x() + 1) - plot->invTransform(QwtPlot::xBottom, end.x()));
        const double perPixelY = std::abs(plot->invTransform(QwtPlot::yLeft, end.y() + 1) - plot->invTransform(QwtPlot::yLeft, end.y()));
        QVERIFY(std::abs(m_panel->config().kp - 6.0) <= perPixelX);
        QVERIFY(std::abs(m_panel->config().ki - 3000.0) <= perPixelY);
        QVERIFY(std::abs(m_panel->gainEditor(0)->value() - m_panel->config().kp) < 1e-3);
        const auto after = m_panel->stepPlot()->curveSamples("PI closed loop (linear)");
        QVERIFY(std::abs(after[200].y() - before[200].y()) > 1.0); // the step plot followed
        QVERIFY(std::abs(plot->marker().x() - m_panel->config().kp) < 1e-9);
    }

    void sliderChangesTheGain()
    {
        QSlider *slider = m_panel->gainEditor(0)->slider();
        slider->setValue(slider->maximum());
        QVERIFY(std::abs(m_panel->config().kp - 10.0) < 1e-9); // top of the Kp axis
    }

    void firmwareModeUsesTheZPlane()
    {
        m_panel->setMode(ControllerDesignPanel::Mode::IncrementalPd);
        QCOMPARE(m_panel->regionPlot()->marker(), QPointF(0.21, 0.004));
        QVERIFY(m_panel->currentGainsStable());
        QVERIFY(m_panel->poleZeroPlot()->hasCurve("unit circle"));
        QVERIFY(m_panel->stepPlot()->hasCurve("firmware loop H(z)"));
        m_panel->setGains(0.21, -0.01); // below Kd_min = −Ts/K
        QVERIFY(!m_panel->currentGainsStable());
        QVERIFY(!m_panel->regionPlot()->markerShownStable());
        QVERIFY(!m_panel->regionPlot()->shadedStable(0.21, -0.01));
    }

    void badConfigKeepsTheLastGoodValues()
    {
        QTemporaryDir dir;
        QFile f(dir.filePath("bad.json"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format": "ssl-station wheel motor", "version": 1, "plant": {"motor_tau_s": "slow"}})");
        f.close();
        const WheelMotorConfig before = m_panel->config();
        QVERIFY(!m_panel->loadConfig(f.fileName()));
        QVERIFY(m_panel->config() == before);
        QVERIFY2(m_panel->statusText().contains("keeping the current values"), qPrintable(m_panel->statusText()));
        QVERIFY(m_panel->statusText().contains("plant."));
        // A good file loads.
        QVERIFY(m_panel->saveConfig(dir.filePath("good.json")));
        QVERIFY(m_panel->loadConfig(dir.filePath("good.json")));
    }

    void importMeasuredStep()
    {
        QTemporaryDir dir;
        QFile f(dir.filePath("step.csv"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        for (int i = 0; i <= 300; ++i) {
            const double t = i * 0.001;
            f.write(QByteArray::number(t) + "," + QByteArray::number(t > 0.025 ? 540.0 * (1 - std::exp(-(t - 0.025) / 0.0215)) : 0.0) + "\n");
        }
        f.close();
        QVERIFY(m_panel->importStepCsv(f.fileName()));
        QVERIFY(m_panel->stepPlot()->hasCurve("measured"));
        const auto fitted = m_panel->stepPlot()->curveSamples("fitted model");
        QCOMPARE(fitted.size(), 301);
        QVERIFY(std::abs(fitted.last().y() - 540.0 * (1 - std::exp(-0.275 / 0.0215))) < 0.5);
        m_panel->useFitAsPlant();
        QVERIFY(std::abs(m_panel->config().motorTau_s - 0.0215) < 1e-4);
        QVERIFY(std::abs(m_panel->config().responseDelay_s - 0.025) < 1e-4);
        QVERIFY(!m_panel->importStepCsv(dir.filePath("missing.csv")));
        QVERIFY(m_panel->statusText().contains("cannot open"));
    }

    void exports()
    {
        QTemporaryDir dir;
        QVERIFY(m_panel->exportPlot(dir.filePath("step.png")));
        const QImage png(dir.filePath("step.png"));
        QVERIFY(!png.isNull());
        QVERIFY(png.width() >= 1000);
        QVERIFY(m_panel->exportPlot(dir.filePath("step.svg")));
        QFile svg(dir.filePath("step.svg"));
        QVERIFY(svg.open(QIODevice::ReadOnly));
        QVERIFY(svg.readAll().contains("<svg"));
        QVERIFY(m_panel->exportData(dir.filePath("step.csv")));
        QFile csv(dir.filePath("step.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QByteArray text = csv.readAll();
        QVERIFY(text.startsWith("curve,x,y\n"));
        QVERIFY(text.contains("\"PI closed loop (linear)\",300,"));
        QVERIFY(!m_panel->exportPlot(dir.filePath("step.bmpx")));
        QVERIFY(m_panel->statusText().contains("unknown image type"));
    }

private:
    std::unique_ptr<ControllerDesignPanel> m_panel;
};

QTEST_MAIN(TestControllerDesignPanel)
#include "tst_controllerdesignpanel.moc"
