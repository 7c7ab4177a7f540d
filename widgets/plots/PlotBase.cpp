#include "widgets/plots/PlotBase.h"

#include <qwt_plot_legenditem.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_renderer.h>
#include <qwt_symbol.h>

#include <QFileInfo>
#include <QSaveFile>
#include <QTextStream>

namespace ssl::widgets {

PlotBase::PlotBase(const QString &title, QWidget *parent)
    : QwtPlot(parent)
{
    QwtText t(title);
    QFont f = t.font();
    f.setPointSizeF(f.pointSizeF() * 0.95);
    f.setBold(true);
    t.setFont(f);
    setTitle(t);
    setCanvasBackground(Qt::white);
    auto *grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(0, 0, 0, 40), 0.0, Qt::DotLine);
    grid->attach(this);
    // The legend sits inside the canvas: the panels are dense and a legend
    // below each plot would take a third of its height.
    auto *legend = new QwtPlotLegendItem;
    legend->setAlignment(Qt::AlignBottom | Qt::AlignRight);
    legend->setMaxColumns(1);
    legend->setBackgroundMode(QwtPlotLegendItem::LegendBackground);
    legend->setBackgroundBrush(QColor(255, 255, 255, 210));
    legend->setBorderPen(QPen(QColor(160, 160, 160)));
    legend->setBorderRadius(3);
    legend->setMargin(2);
    legend->setSpacing(1);
    QFont small = legend->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    legend->setFont(small);
    legend->attach(this);
    if (auto *c = qobject_cast<QwtPlotCanvas *>(canvas()))
        c->setFrameStyle(QFrame::Box | QFrame::Plain);
    setMinimumSize(260, 200);
}

void PlotBase::setAxisTitles(const QString &x, const QString &y)
{
    setAxisTitle(QwtPlot::xBottom, x);
    setAxisTitle(QwtPlot::yLeft, y);
}

QwtPlotCurve *PlotBase::curve(const QString &name, const QPen &pen, bool dots, bool inLegend)
{
    for (QwtPlotCurve *c : qAsConst(m_curves))
        if (c->title().text() == name)
            return c;
    auto *c = new QwtPlotCurve(name);
    c->setRenderHint(QwtPlotItem::RenderAntialiased);
    c->setPen(pen);
    if (dots) {
        c->setStyle(QwtPlotCurve::Dots);
        c->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(pen.color()), QPen(pen.color()), QSize(4, 4)));
    }
    c->setItemAttribute(QwtPlotItem::Legend, inLegend);
    c->attach(this);
    m_curves.append(c);
    return c;
}

bool PlotBase::hasCurve(const QString &name) const
{
    return curveNames().contains(name);
}

void PlotBase::removeCurve(const QString &name)
{
    for (int i = 0; i < m_curves.size(); ++i) {
        if (m_curves[i]->title().text() == name) {
            QwtPlotCurve *c = m_curves.takeAt(i);
            c->detach();
            delete c;
            return;
        }
    }
}

QStringList PlotBase::curveNames() const
{
    QStringList names;
    for (const QwtPlotCurve *c : m_curves)
        names << c->title().text();
    return names;
}

QVector<QPointF> PlotBase::curveSamples(const QString &name) const
{
    QVector<QPointF> out;
    for (const QwtPlotCurve *c : m_curves) {
        if (c->title().text() != name)
            continue;
        out.reserve(static_cast<int>(c->dataSize()));
        for (size_t i = 0; i < c->dataSize(); ++i)
            out.append(c->sample(static_cast<int>(i)));
    }
    return out;
}

QString PlotBase::exportImage(const QString &path, const QSize &pixels)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") && suffix != QLatin1String("pdf"))
        return tr("%1: unknown image type (use .png, .svg or .pdf)").arg(path);
    constexpr double kDpi = 100.0;
    const QSizeF mm(pixels.width() * 25.4 / kDpi, pixels.height() * 25.4 / kDpi);
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    renderer.renderDocument(this, path, suffix, mm, static_cast<int>(kDpi));
    if (!QFileInfo::exists(path))
        return tr("%1: could not be written").arg(path);
    return {};
}

QString PlotBase::exportCsv(const QString &path) const
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        return tr("%1: cannot write: %2").arg(path, file.errorString());
    QTextStream out(&file);
    out.setCodec("UTF-8"); // curve names carry units and Greek letters
    out << "curve,x,y\n";
    for (const QwtPlotCurve *c : m_curves) {
        const QString name = c->title().text();
        for (size_t i = 0; i < c->dataSize(); ++i) {
            const QPointF p = c->sample(static_cast<int>(i));
            out << '"' << name << "\"," << QString::number(p.x(), 'g', 10) << ',' << QString::number(p.y(), 'g', 10)
                << '\n';
        }
    }
    out.flush();
    if (!file.commit())
        return tr("%1: cannot write: %2").arg(path, file.errorString());
    return {};
}

} // namespace ssl::widgets
