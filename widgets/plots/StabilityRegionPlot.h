#pragma once

#include "lti/LinearStabilityRegion.h"
#include "lti/StabilityMap.h"
#include "widgets/plots/PlotBase.h"

#include <memory>

class QwtPlotMarker;
class QwtPlotSpectrogram;

namespace ssl::widgets {

// A gain plane with the stable region shaded (from a StabilityMap), the
// closed-form Routh/Jury boundary lines drawn over it, and the current gains as
// a marker the user drags. Dragging emits gainsDragged; the owner recomputes
// and calls setMarker.
class StabilityRegionPlot : public PlotBase
{
    Q_OBJECT
public:
    explicit StabilityRegionPlot(QWidget *parent = nullptr);

    void setMap(std::shared_ptr<const lti::StabilityMap> map, const QString &xName, const QString &yName);
    // Boundary lines of the half-planes, clipped to the map's range.
    void setBoundaries(const std::vector<lti::HalfPlane> &conditions);
    void setMarker(double g1, double g2, bool stable);

    std::shared_ptr<const lti::StabilityMap> map() const { return m_map; }
    QPointF marker() const;
    bool markerShownStable() const { return m_markerStable; }
    // Shaded as stable at this gain point (nearest grid cell)?
    bool shadedStable(double g1, double g2) const;

Q_SIGNALS:
    void gainsDragged(double g1, double g2);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    std::shared_ptr<const lti::StabilityMap> m_map;
    QwtPlotSpectrogram *m_region = nullptr;
    QwtPlotMarker *m_marker = nullptr;
    bool m_markerStable = false;
    bool m_dragging = false;
};

} // namespace ssl::widgets
