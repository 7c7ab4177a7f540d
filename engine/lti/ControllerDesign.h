#pragma once

#include "lti/GainParametrizedController.h"
#include "lti/Jury.h"
#include "lti/LinearStabilityRegion.h"
#include "lti/Routh.h"
#include "lti/StabilityMap.h"
#include "lti/StepMetrics.h"
#include "lti/TimeSeries.h"
#include "lti/TransferFunction.h"
#include "lti/WheelMotorConfig.h"

#include <complex>
#include <vector>

namespace ssl::lti {

// What to compute for a wheel speed loop design.
struct ControllerDesignOptions
{
    double reference_Hz = 200.0;  // the step the thesis plots (Figs. 3.12, 3.14)
    double horizon_s = 0.3;
    double fineStep_s = 1e-4;     // grid of the continuous-time responses
    bool includeDelay = false;    // add the configured response delay to the simulations
                                  // and to the discrete model (the thesis designs without it)
};

// The continuous PI design of thesis 3.3.1–3.3.4.
struct ContinuousDesign
{
    TransferFunction plant;        // duty → Hz
    TransferFunction controller;   // C(s)
    TransferFunction loopGain;     // C(s)·G(s), "open loop"
    TransferFunction closedLoop;   // H(s) = CG / (1 + CG)
    std::vector<std::complex<double>> poles, zeros;
    RouthResult routh;             // of H's denominator
    bool stable = false;
    std::vector<HalfPlane> region; // Routh conditions in (Kp, Ki)
    RegionEdges regionEdges;

    TimeSeries openLoopStep;       // plant driven by a duty equal to the reference (Fig. 3.12)
    TimeSeries closedLoopStep;     // linear H(s), no saturation or delay
    TimeSeries saturatedStep;      // time simulation: PWM clamp [0, pwmSteps] (+ delay if asked)
    StepMetrics openLoopMetrics, closedLoopMetrics, saturatedMetrics;
};

// The firmware's digital loop of thesis 3.3.6.
struct DiscreteDesign
{
    double ts_s = 0.0;
    double delay_s = 0.0;             // included in plant when options.includeDelay
    TransferFunction plant;           // exact ZOH of the configured plant (2nd order with actuator)
    TransferFunction firstOrderPlant; // the thesis's approximation K(1−p)/(z−p), p = e^{−Ts/τm} (eq. 3.39)
    TransferFunction controller;      // C(z) of eq. 3.45
    TransferFunction closedLoop;      // H(z) on the exact plant
    std::vector<std::complex<double>> poles, zeros;
    JuryResult jury;
    bool stable = false;
    // Jury conditions (eq. 3.47) for the first-order plant, in (Kp_dis, Kd_dis).
    std::vector<HalfPlane> firstOrderRegion;
    RegionEdges firstOrderEdges;

    TimeSeries linearStep;            // samples of H(z) (exact plant), one per Ts
    TimeSeries simulatedStep;         // sampled-data simulation, PWM clamp ±pwmSteps, fine grid
    TimeSeries simulatedDuty;
    StepMetrics linearMetrics, simulatedMetrics;
};

struct ControllerDesignResult
{
    WheelMotorConfig config;
    ControllerDesignOptions options;
    ContinuousDesign continuous;
    DiscreteDesign discrete;
};

// Everything the controller design panel and `ssl-station control` show, from
// a configuration: the GUI never computes, it shows this.
class ControllerDesign
{
public:
    static ControllerDesignResult analyse(const WheelMotorConfig &config, const ControllerDesignOptions &options = {});

    // Characteristic polynomials affine in the gains, for region sweeps.
    static AffineCharacteristic continuousLoop(const WheelMotorConfig &config);
    enum class DiscretePlant { Exact, FirstOrder };
    static AffineCharacteristic discreteLoop(const WheelMotorConfig &config, DiscretePlant plant, bool includeDelay);

    static TransferFunction discretePlant(const WheelMotorConfig &config, DiscretePlant plant, bool includeDelay);

    // Default sweep ranges that frame each region (the continuous one is
    // unbounded above: it is cut at a few times the design point).
    static GainAxis defaultKpAxis(int steps = 400);
    static GainAxis defaultKiAxis(const WheelMotorConfig &config, int steps = 400);
    static GainAxis defaultKpDisAxis(const WheelMotorConfig &config, int steps = 400);
    static GainAxis defaultKdDisAxis(const WheelMotorConfig &config, int steps = 400);

    // Zooms a window onto the stable set of `loop` (a delay can shrink it to a
    // corner of the default window), keeping the point (g1, g2) in view.
    // Returns the window with `steps` points per axis.
    static std::pair<GainAxis, GainAxis> frameStableRegion(const AffineCharacteristic &loop, GainAxis x, GainAxis y,
                                                           double g1, double g2, int steps);
};

} // namespace ssl::lti
