#include "widgets/plots/StabilityRegionPlot.h"

#include <qwt_color_map.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_spectrogram.h>
#include <qwt_raster_data.h>
#include <qwt_scale_map.h>
#include <qwt_symbol.h>

#include <QMouseEvent>

#include <algorithm>
#include <cmath>

namespace ssl::widgets {

namespace {

// Nearest-cell view of a StabilityMap for the spectrogram: 1 stable, 0 not.
class StabilityRaster : public QwtRasterData
{
public:
    explicit StabilityRaster(std::shared_ptr<const lti::StabilityMap> map)
        : m_map(std::move(map))
    {
        setInterval(Qt::XAxis, QwtInterval(m_map->x.min, m_map->x.max));
        setInterval(Qt::YAxis, QwtInterval(m_map->y.min, m_map->y.max));
        setInterval(Qt::ZAxis, QwtInterval(0.0, 1.0));
    }

    double value(double x, double y) const override
    {
        const auto index = [](const lti::GainAxis &a, double v) {
            if (a.steps < 2 || a.max == a.min)
                return 0;
            const double f = (v - a.min) / (a.max - a.min) * (a.steps - 1);
            return std::clamp(static_cast<int>(std::lround(f)), 0, a.steps - 1);
        };
        return m_map->at(index(m_map->x, x), index(m_map->y, y)) ? 1.0 : 0.0;
    }

private:
    std::shared_ptr<const lti::StabilityMap> m_map;
};

} // namespace

StabilityRegionPlot::StabilityRegionPlot(QWidget *parent)
    : PlotBase(tr("Stability region"), parent)
{
    m_region = new QwtPlotSpectrogram(tr("stable"));
    auto *colors = new QwtLinearColorMap(QColor(255, 235, 235), QColor(170, 215, 255));
    m_region->setColorMap(colors);
    m_region->setRenderThreadCount(1);
    m_region->setItemAttribute(QwtPlotItem::Legend, false);
    m_region->attach(this);

    m_marker = new QwtPlotMarker(tr("current gains"));
    m_marker->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(Qt::darkGreen), QPen(Qt::black, 1.5), QSize(12, 12)));
    m_marker->setItemAttribute(QwtPlotItem::Legend, false);
    m_marker->attach(this);
    canvas()->installEventFilter(this);
    canvas()->setCursor(Qt::CrossCursor);
    canvas()->setToolTip(tr("Drag the marker (or click anywhere) to change the gains.\n"
                            "Blue: stable closed loop. Red: unstable."));
}

void StabilityRegionPlot::setMap(std::shared_ptr<const lti::StabilityMap> map, const QString &xName,
                                 const QString &yName)
{
    m_map = std::move(map);
    m_region->setData(new StabilityRaster(m_map));
    setAxisScale(QwtPlot::xBottom, m_map->x.min, m_map->x.max);
    setAxisScale(QwtPlot::yLeft, m_map->y.min, m_map->y.max);
    setAxisTitles(xName, yName);
    replot();
}

void StabilityRegionPlot::setBoundaries(const std::vector<lti::HalfPlane> &conditions)
{
    for (const QString &name : curveNames())
        removeCurve(name);
    if (!m_map)
        return;
    const double x0 = m_map->x.min, x1 = m_map->x.max;
    const double y0 = m_map->y.min, y1 = m_map->y.max;
    int i = 0;
    for (const auto &h : conditions) {
        QVector<QPointF> pts;
        if (h.c2 != 0.0) {
            for (double x : {x0, x1})
                pts.append({x, -(h.c0 + h.c1 * x) / h.c2});
        } else if (h.c1 != 0.0) {
            const double x = -h.c0 / h.c1;
            pts = {{x, y0}, {x, y1}};
        } else {
            continue; // a constant condition draws no line
        }
        QwtPlotCurve *c = curve(QStringLiteral("boundary %1: %2").arg(++i).arg(QString::fromStdString(h.source)),
                                QPen(QColor(40, 40, 40), 1.2, Qt::DashLine), false, false);
        c->setSamples(pts);
        c->setItemAttribute(QwtPlotItem::AutoScale, false);
    }
    replot();
}

void StabilityRegionPlot::setMarker(double g1, double g2, bool stable)
{
    m_markerStable = stable;
    m_marker->setValue(g1, g2);
    auto *symbol = new QwtSymbol(QwtSymbol::Ellipse, QBrush(stable ? QColor(0, 140, 0) : QColor(220, 0, 0)),
                                 QPen(Qt::black, 1.5), QSize(12, 12));
    m_marker->setSymbol(symbol);
    m_marker->setLabel(QwtText(stable ? tr("stable") : tr("UNSTABLE")));
    // Keep the label inside the canvas near the right edge.
    const bool rightHalf = m_map && g1 > 0.5 * (m_map->x.min + m_map->x.max);
    m_marker->setLabelAlignment((rightHalf ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignTop);
    replot();
}

QPointF StabilityRegionPlot::marker() const
{
    return m_marker->value();
}

bool StabilityRegionPlot::shadedStable(double g1, double g2) const
{
    if (!m_map)
        return false;
    return StabilityRaster(m_map).value(g1, g2) > 0.5;
}

bool StabilityRegionPlot::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == canvas() && m_map) {
        const auto type = event->type();
        if (type == QEvent::MouseButtonPress || (type == QEvent::MouseMove && m_dragging)) {
            auto *mouse = static_cast<QMouseEvent *>(event);
            if (type == QEvent::MouseButtonPress && mouse->button() != Qt::LeftButton)
                return false;
            m_dragging = true;
            const double g1 = invTransform(QwtPlot::xBottom, mouse->pos().x());
            const double g2 = invTransform(QwtPlot::yLeft, mouse->pos().y());
            Q_EMIT gainsDragged(std::clamp(g1, m_map->x.min, m_map->x.max), std::clamp(g2, m_map->y.min, m_map->y.max));
            return true;
        }
        if (type == QEvent::MouseButtonRelease) {
            m_dragging = false;
            return true;
        }
    }
    return PlotBase::eventFilter(watched, event);
}

} // namespace ssl::widgets
