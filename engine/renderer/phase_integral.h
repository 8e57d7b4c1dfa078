// The normalisation of the clouds' dual-lobe phase. cloud_math.h's cloud_phase takes the larger of
// two Henyey-Greenstein lobes, which does not integrate to 1: for the shipped light.* keys it
// integrates to 1.30 over the sphere. The path-traced reference divides by the integral so that
// scattering conserves energy, and with light.normalised_phase (the default) so does the march.
#pragma once

#include "io/scene.h"

namespace nimbus {

// 1 / the integral over the sphere of cloud_phase for the scene's light.eccentricity,
// silver_intensity and silver_spread: 1 without the silver lobe, less with it (0.77 for the
// shipped keys). Remembers its last inputs, so a frame that did not change them pays nothing.
float cloud_phase_scale(const Scene& scene);

}  // namespace nimbus
