#pragma once

#include "lti/TimeSeries.h"

#include <qwt_series_data.h>

#include <memory>

namespace ssl::widgets {

// Lets a Qwt curve read an engine TimeSeries in place: the curve shares the
// immutable series instead of copying it into QPointF vectors.
class TimeSeriesData : public QwtSeriesData<QPointF>
{
public:
    explicit TimeSeriesData(std::shared_ptr<const lti::TimeSeries> series, double timeScale = 1.0);

    size_t size() const override;
    QPointF sample(size_t i) const override;
    QRectF boundingRect() const override;

private:
    std::shared_ptr<const lti::TimeSeries> m_series;
    double m_timeScale;
    QRectF m_bounds;
};

} // namespace ssl::widgets
