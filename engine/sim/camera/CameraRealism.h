#pragma once

#include <cstdint>

namespace ssl::sim {

// One realism effect: off, or on with a strength (1 = a typical real field;
// 0 = no effect even when enabled). Each knob documents what 1 means.
struct RealismKnob
{
    bool enabled = false;
    double strength = 1.0;

    double effective() const { return enabled && strength > 0.0 ? strength : 0.0; }
    static RealismKnob on(double s = 1.0) { return {true, s}; }
};

// The imperfections of a real overhead camera. All random parts are drawn
// from `seed` (and the camera id and frame number), so a frame is a pure
// function of (world, seed, camera, frame number).
struct CameraRealism
{
    // Illumination falling off across the field: at 1, ±kLightingAmplitude
    // from the brightest to the darkest corner (a random direction per camera).
    RealismKnob lightingGradient;
    // Lens vignetting: at 1, the image corners get (1 − kVignettingAtCorner) of the centre's light.
    RealismKnob vignetting;
    // Sensor noise: at 1, Gaussian with σ = kNoiseSigma_dn per channel.
    RealismKnob sensorNoise;
    // White balance off: at 1, per-channel gains within ±kColorGainSpread and
    // offsets within ±kColorOffset_dn (random per camera).
    RealismKnob colorShift;
    // Motion blur: exposure = strength × kExposure_s; moving objects smear
    // along their velocity over it.
    RealismKnob motionBlur;
    // Occasional occlusion (a referee's arm, a cable): at 1, a frame has an
    // occluder with probability kOcclusionProbability.
    RealismKnob occlusion;
    std::uint64_t seed = 1;

    static constexpr double kLightingAmplitude = 0.25;
    static constexpr double kVignettingAtCorner = 0.35;
    static constexpr double kNoiseSigma_dn = 3.0;
    static constexpr double kColorGainSpread = 0.08;
    static constexpr double kColorOffset_dn = 6.0;
    static constexpr double kExposure_s = 0.008;
    static constexpr double kOcclusionProbability = 0.05;

    // Everything on at strength 1 (what vision's accuracy is measured with).
    static CameraRealism typical(std::uint64_t seed = 1)
    {
        CameraRealism r;
        r.lightingGradient = r.vignetting = r.sensorNoise = r.colorShift = r.motionBlur = r.occlusion =
            RealismKnob::on();
        r.seed = seed;
        return r;
    }
};

} // namespace ssl::sim
