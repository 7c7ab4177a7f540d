#include "widgets/plots/TimeSeriesData.h"

#include <algorithm>
#include <cmath>

namespace ssl::widgets {

TimeSeriesData::TimeSeriesData(std::shared_ptr<const lti::TimeSeries> series, double timeScale)
    : m_series(std::move(series))
    , m_timeScale(timeScale)
{
    if (!m_series || m_series->empty()) {
        m_bounds = QRectF(0, 0, -1, -1); // invalid: nothing to autoscale on
        return;
    }
    double lo = INFINITY, hi = -INFINITY;
    for (double v : m_series->value) {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    if (!std::isfinite(lo))
        lo = hi = 0.0;
    const double t0 = m_series->t.front() * m_timeScale;
    const double t1 = m_series->t.back() * m_timeScale;
    m_bounds = QRectF(QPointF(t0, lo), QPointF(t1, hi));
}

size_t TimeSeriesData::size() const
{
    return m_series ? m_series->size() : 0;
}

QPointF TimeSeriesData::sample(size_t i) const
{
    return {m_series->t[i] * m_timeScale, m_series->value[i]};
}

QRectF TimeSeriesData::boundingRect() const
{
    return m_bounds;
}

} // namespace ssl::widgets
