#pragma once

#include "widgets/plots/PlotBase.h"

#include <complex>
#include <vector>

namespace ssl::widgets {

// Poles (×) and zeros (○) in the s-plane, or in the z-plane with the unit circle.
class PoleZeroPlot : public PlotBase
{
    Q_OBJECT
public:
    explicit PoleZeroPlot(QWidget *parent = nullptr);

    void setRoots(const std::vector<std::complex<double>> &poles, const std::vector<std::complex<double>> &zeros,
                  bool discrete);

private:
    void fitView(const std::vector<std::complex<double>> &all, bool discrete);
    std::vector<std::complex<double>> m_lastPoles;
};

} // namespace ssl::widgets
