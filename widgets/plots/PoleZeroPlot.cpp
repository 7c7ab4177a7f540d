#include "widgets/plots/PoleZeroPlot.h"

#include <qwt_plot_curve.h>
#include <qwt_symbol.h>

#include <algorithm>
#include <cmath>

namespace ssl::widgets {

PoleZeroPlot::PoleZeroPlot(QWidget *parent)
    : PlotBase(tr("Closed-loop poles and zeros"), parent)
{
}

void PoleZeroPlot::setRoots(const std::vector<std::complex<double>> &poles,
                            const std::vector<std::complex<double>> &zeros, bool discrete)
{
    const QString var = discrete ? QStringLiteral("z") : QStringLiteral("s");
    setAxisTitles(tr("Re %1").arg(var), tr("Im %1").arg(var));

    auto points = [](const std::vector<std::complex<double>> &roots) {
        QVector<QPointF> pts;
        for (const auto &r : roots)
            pts.append({r.real(), r.imag()});
        return pts;
    };
    QwtPlotCurve *p = curve(tr("poles"), QPen(Qt::NoPen));
    p->setStyle(QwtPlotCurve::NoCurve);
    p->setSymbol(new QwtSymbol(QwtSymbol::XCross, QBrush(), QPen(QColor(200, 0, 0), 2.0), QSize(11, 11)));
    p->setSamples(points(poles));
    QwtPlotCurve *z = curve(tr("zeros"), QPen(Qt::NoPen));
    z->setStyle(QwtPlotCurve::NoCurve);
    z->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(), QPen(QColor(0, 0, 200), 2.0), QSize(10, 10)));
    z->setSamples(points(zeros));

    removeCurve(discrete ? tr("imaginary axis") : tr("unit circle"));
    QwtPlotCurve *boundary = curve(discrete ? tr("unit circle") : tr("imaginary axis"), QPen(Qt::gray, 1.0), false, false);
    boundary->setItemAttribute(QwtPlotItem::AutoScale, false);
    QVector<QPointF> line;
    if (discrete) {
        for (int i = 0; i <= 180; ++i) {
            const double a = 2.0 * M_PI * i / 180.0;
            line.append({std::cos(a), std::sin(a)});
        }
    } else {
        line = {{0.0, -1e9}, {0.0, 1e9}};
    }
    boundary->setSamples(line);

    m_lastPoles = poles;
    std::vector<std::complex<double>> all(poles);
    all.insert(all.end(), zeros.begin(), zeros.end());
    fitView(all, discrete);
    replot();
}

void PoleZeroPlot::fitView(const std::vector<std::complex<double>> &all, bool discrete)
{
    if (discrete) {
        // Frame the poles (and the unit circle); far zeros (a fractional delay puts some
        // at |z| ≈ 2.5) are named below rather than shrinking the poles to a dot.
        double r = 1.2;
        for (const auto &v : m_lastPoles)
            r = std::max(r, 1.1 * std::abs(v));
        r = std::min(r, 10.0);
        int outside = 0;
        for (const auto &v : all)
            outside += (std::abs(v.real()) > r || std::abs(v.imag()) > r) ? 1 : 0;
        setFooter(outside ? tr("%1 zero(s) off scale").arg(outside) : QString());
        setAxisScale(QwtPlot::xBottom, -r, r);
        setAxisScale(QwtPlot::yLeft, -r, r);
        return;
    }
    // Continuous: frame the dominant (slowest) roots; a far actuator pole
    // (−4000 s⁻¹) would squash everything else, so it is left off-screen when
    // it is more than 20× further out than the next one, and named below.
    std::vector<std::complex<double>> sorted(all);
    std::sort(sorted.begin(), sorted.end(), [](const auto &a, const auto &b) { return std::abs(a) < std::abs(b); });
    double extent = 10.0;
    QStringList offScale;
    for (size_t i = 0; i < sorted.size(); ++i) {
        if (i > 0 && std::abs(sorted[i]) > 20.0 * std::max(std::abs(sorted[i - 1]), 1e-9)) {
            for (size_t j = i; j < sorted.size(); ++j)
                offScale << QString::number(sorted[j].real(), 'g', 6) +
                                (sorted[j].imag() != 0.0 ? QStringLiteral("%1%2i").arg(sorted[j].imag() > 0 ? "+" : "").arg(sorted[j].imag(), 0, 'g', 4) : QString());
            break;
        }
        extent = std::max(extent, std::abs(sorted[i]));
    }
    setFooter(offScale.isEmpty() ? QString() : tr("off scale: %1").arg(offScale.join(QStringLiteral(", "))));
    extent *= 1.3;
    setAxisScale(QwtPlot::xBottom, -extent, 0.3 * extent);
    setAxisScale(QwtPlot::yLeft, -0.8 * extent, 0.8 * extent);
}

} // namespace ssl::widgets
