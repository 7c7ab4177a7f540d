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
    // Carpet texture (issue 17): at 1, the carpet's brightness varies by up to
    // ±kCarpetTextureAmplitude in patches ~kCarpetPatch_m across and flecks
    // ~kCarpetFleck_m across (about a marker's size in the image), with a
    // hue wobble of ±kCarpetHueWobble on the green channel. The same carpet for every camera.
    RealismKnob carpetTexture;
    // Which carpet: 0 is the nominal green, 1 … kCarpetVariants − 1 others
    // (darker, bluer, yellower, greyer). Values outside wrap around.
    int carpetVariant = 0;
    // Colour cast of the hall's light (the same for every camera, unlike
    // colorShift's per-camera white balance): at 1, per-channel gains within ±kColorCastSpread.
    RealismKnob colorCast;
    // Marker colours that vary between robots (paint, paper, wear): at 1,
    // each robot's dots of one colour get per-channel gains within ±kMarkerColorSpread.
    RealismKnob markerVariation;
    // Daylight through the hall's windows changing over time (issue 17's
    // online colour update): at 1, the light on the whole field drifts
    // smoothly within 1 ± kDaylightLevelSpread (two sines of periods in
    // [kDaylightMinPeriod_s, kDaylightMaxPeriod_s]) and its colour within
    // per-channel gains of ±kDaylightCastSpread (another such period), all
    // drawn from the seed. It is 1 at time 0 and a function of the frame's time
    // stamp only (SyntheticCamera::daylightGain), the same for every camera.
    RealismKnob daylight;
    std::uint64_t seed = 1;

    static constexpr double kLightingAmplitude = 0.25;
    static constexpr double kVignettingAtCorner = 0.35;
    static constexpr double kNoiseSigma_dn = 3.0;
    static constexpr double kColorGainSpread = 0.08;
    static constexpr double kColorOffset_dn = 6.0;
    static constexpr double kExposure_s = 0.008;
    static constexpr double kOcclusionProbability = 0.05;
    static constexpr double kCarpetTextureAmplitude = 0.3;
    static constexpr double kCarpetPatch_m = 0.25;
    static constexpr double kCarpetFleck_m = 0.04;
    static constexpr double kCarpetHueWobble = 0.12;
    static constexpr int kCarpetVariants = 5;
    static constexpr double kColorCastSpread = 0.15;
    static constexpr double kMarkerColorSpread = 0.12;
    static constexpr double kDaylightLevelSpread = 0.4;
    static constexpr double kDaylightCastSpread = 0.08;
    static constexpr double kDaylightMinPeriod_s = 120.0;
    static constexpr double kDaylightMaxPeriod_s = 300.0;
    // Strengths of the hard preset: vignetting 1.5 leaves the corners
    // 1 − 1.5 · kVignettingAtCorner ≈ 48 % of the centre's light.
    static constexpr double kHardVignetting = 1.5;
    static constexpr double kHardColorShift = 2.0;

    // Everything on at strength 1 (what vision's accuracy is measured with).
    static CameraRealism typical(std::uint64_t seed = 1)
    {
        CameraRealism r;
        r.lightingGradient = r.vignetting = r.sensorNoise = r.colorShift = r.motionBlur = r.occlusion =
            RealismKnob::on();
        r.seed = seed;
        return r;
    }
    // A camera unlike the one the shipped thresholds were made for (issue 17):
    // typical, plus carpet texture, another carpet, strong vignetting, twice
    // the white-balance error, a colour cast and marker colours varying between robots.
    static CameraRealism hard(std::uint64_t seed = 1, int carpetVariant = 1)
    {
        CameraRealism r = typical(seed);
        r.carpetTexture = r.colorCast = r.markerVariation = RealismKnob::on();
        r.vignetting = RealismKnob::on(kHardVignetting);
        r.colorShift = RealismKnob::on(kHardColorShift);
        r.carpetVariant = carpetVariant;
        return r;
    }
};

} // namespace ssl::sim
