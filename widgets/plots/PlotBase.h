#pragma once

#include <qwt_plot.h>

#include <QPen>
#include <QString>
#include <QVector>

class QwtPlotCurve;

namespace ssl::widgets {

// Our face of Qwt: a plot with grid, legend, named curves, and export to
// PNG/SVG/PDF and CSV. Panels use this, not Qwt directly, so a change of
// plotting library stays inside widgets/plots/.
class PlotBase : public QwtPlot
{
    Q_OBJECT
public:
    explicit PlotBase(const QString &title, QWidget *parent = nullptr);

    void setAxisTitles(const QString &x, const QString &y);
    // Finds or creates the curve called `name`. Style: solid line; `dots` draws
    // samples only (for discrete sequences); `inLegend` false keeps it out of the legend.
    QwtPlotCurve *curve(const QString &name, const QPen &pen = QPen(), bool dots = false, bool inLegend = true);
    bool hasCurve(const QString &name) const;
    void removeCurve(const QString &name);
    QStringList curveNames() const;
    // The samples a curve shows (what the user sees), for tests and CSV export.
    QVector<QPointF> curveSamples(const QString &name) const;

    // File type from the suffix: .png, .svg or .pdf. Returns an error or empty.
    QString exportImage(const QString &path, const QSize &pixels = QSize(1200, 800));
    // Every curve as x,y columns (one block per curve). Returns an error or empty.
    QString exportCsv(const QString &path) const;

private:
    QList<QwtPlotCurve *> m_curves;
};

} // namespace ssl::widgets
