// The scene key table: one row per key a scene file (or `--set`) may set. Everything else about
// a key is generated from its row: the Scene member (io/scene.h), the loader with its default and
// range check, the JSON save, the `nimbus scene-keys` Markdown (docs/scenes.md), the demo's
// widget, the `--set key=value` override (io/scene.cpp), and the key's raw value in the shaders'
// FrameParams.keys (gpu_params.h: `f.keys.clouds_coverage`). It lives beside the shaders because
// GLSL includes it too; it is macros only, which both preprocessors read.
//
// A row is
//   X(group, member, Type, "label", "unit", min, max, default, "meaning")
// - group, member: the key is "group.member" and the field Scene::group.member;
// - Type: Number (a float), Integer (a float holding a whole number), Switch (a bool; write
//   "on/off", 0, 1 for unit and range), Text (a std::string; "path", 0, 0, "") or Choice (a
//   std::string that must be one of the names the unit lists, "a|b|c", 0, 0, "a");
// - label: a short human name, shown by the demo next to the unit;
// - min, max: the range the renderer handles sensibly (checked on load), default inside it;
// - meaning: one line for the docs and the demo's tooltip.
// Rows of a group are in documentation order; NIMBUS_SCENE_GROUPS orders the groups.
#ifndef NIMBUS_SCENE_TABLE_H  // not #pragma once: GLSL includes this file too
#define NIMBUS_SCENE_TABLE_H

// clang-format off
#define NIMBUS_SCENE_KEYS_camera(X) \
  X(camera, east_km, Number, "east", "km", -1000, 1000, 0, "camera position east of the origin") \
  X(camera, north_km, Number, "north", "km", -1000, 1000, 0, "camera position north of the origin") \
  X(camera, altitude_m, Number, "altitude", "m", 0, 12000, 50, "camera height above the ground") \
  X(camera, fov_deg, Number, "field of view", "degrees", 10, 120, 60, "vertical field of view") \
  X(camera, yaw_deg, Number, "yaw", "degrees", -360, 360, 0, "view direction: 0 north (-z), 90 east (+x)") \
  X(camera, pitch_deg, Number, "pitch", "degrees", -89, 89, 8, "view elevation above the horizon")

// A camera path: constant rates from the camera above, one frame every frame_s seconds (which
// also advances the scene time, so the wind moves the clouds).
#define NIMBUS_SCENE_KEYS_path(X) \
  X(path, yaw_dps, Number, "turn rate", "degrees/s", -360, 360, 0, "camera path: turn rate (positive: to the east)") \
  X(path, pitch_dps, Number, "pitch rate", "degrees/s", -90, 90, 0, "camera path: pitch rate") \
  X(path, forward_mps, Number, "forward speed", "m/s", -5000, 5000, 0, "camera path: horizontal speed along the initial heading") \
  X(path, frame_s, Number, "frame time", "s", 0.001, 60, 0.0333333, "time between frames (advances the path and the wind)")

#define NIMBUS_SCENE_KEYS_sun(X) \
  X(sun, elevation_deg, Number, "elevation", "degrees", -10, 90, 25, "sun height above the horizon") \
  X(sun, azimuth_deg, Number, "azimuth", "degrees", -360, 360, 30, "sun direction, same convention as yaw") \
  X(sun, intensity, Number, "intensity", "", 0, 200, 20, "sun irradiance above the atmosphere (scene units)")

// The one key without a group: Scene::time_s.
#define NIMBUS_SCENE_KEYS_time(X) \
  X(time, time_s, Number, "scene time", "s", 0, 1e6, 0, "scene time: moves the clouds with the wind")

#define NIMBUS_SCENE_KEYS_wind(X) \
  X(wind, speed_mps, Number, "speed", "m/s", 0, 100, 10, "cloud drift speed") \
  X(wind, direction_deg, Number, "direction", "degrees", -360, 360, 90, "direction the wind blows toward, same convention as yaw") \
  X(wind, skew_m, Number, "skew", "m", 0, 5000, 600, "how far cloud tops lean downwind of their bases") \
  X(wind, updraft_mps, Number, "updraft", "m/s", 0, 10, 0.5, "slow upward drift of the noise")

#define NIMBUS_SCENE_KEYS_clouds(X) \
  X(clouds, bottom_km, Number, "bottom", "km", 0.1, 10, 1.5, "cloud layer bottom above the ground") \
  X(clouds, top_km, Number, "top", "km", 0.5, 15, 4.5, "cloud layer top (at least 0.2 km above the bottom)") \
  X(clouds, coverage, Number, "coverage", "x", 0, 2, 1, "scales the weather map's coverage") \
  X(clouds, density, Number, "density", "x", 0, 10, 1, "scales the density everywhere") \
  X(clouds, extinction_per_km, Number, "extinction", "1/km", 1, 500, 40, "extinction at density 1 (how quickly light is lost)") \
  X(clouds, erosion, Number, "erosion", "", 0, 1, 0.6, "how much detail noise eats into the edges") \
  X(clouds, profiles, Text, "profiles", "path", 0, 0, "", "cloud-genus profile table (JSON: density and erosion over height per weather type, docs/cloud-model.md); relative to the scene file, profiles/NAME.json also finds the shipped tables; empty: the classic three gradients") \
  X(clouds, genus_type, Number, "genus type", "", -1, 1, -1, "weather type (profile row) for the whole sky, in [0, 1]; below 0 the weather map's B channel decides")

#define NIMBUS_SCENE_KEYS_noise(X) \
  X(noise, base_period_km, Number, "base period", "km", 1, 200, 14, "tile size of the base-shape volume") \
  X(noise, detail_period_km, Number, "detail period", "km", 0.1, 20, 1.0, "tile size of the detail volume") \
  X(noise, curl_period_km, Number, "curl period", "km", 0.5, 50, 5, "tile size of the curl noise") \
  X(noise, curl_strength_m, Number, "curl strength", "m", 0, 2000, 250, "how far curl noise pushes detail samples")

#define NIMBUS_SCENE_KEYS_weather(X) \
  X(weather, period_km, Number, "period", "km", 5, 1000, 60, "tile size of the weather map") \
  X(weather, cells, Integer, "cells", "", 1, 32, 5, "noise cells across the generated weather map") \
  X(weather, seed, Integer, "seed", "", 0, 1000000, 1, "seed of the generated weather map") \
  X(weather, coverage_bias, Number, "coverage bias", "", -1, 1, 0, "added to the generated coverage") \
  X(weather, precipitation_bias, Number, "precipitation bias", "", -1, 1, 0, "added to the generated precipitation") \
  X(weather, type_bias, Number, "type bias", "", -1, 1, 0.3, "added to the generated type (0 stratus, 0.5 stratocumulus, 1 cumulus)") \
  X(weather, image, Text, "image", "path", 0, 0, "", "PNG or EXR weather map (R coverage, G precipitation, B type) instead of the generated one; relative to the scene file") \
  X(weather, transition_s, Number, "transition", "s", 1, 100000, 300, "how long each state of the scene's weather_states takes to replace the one before (cloud cells grow from their cores; docs/scenes.md)")

#define NIMBUS_SCENE_KEYS_light(X) \
  X(light, eccentricity, Number, "eccentricity", "", 0, 0.99, 0.6, "Henyey-Greenstein g of the main lobe") \
  X(light, silver_intensity, Number, "silver intensity", "", 0, 2, 0.7, "strength of the silver-lining lobe") \
  X(light, silver_spread, Number, "silver spread", "", 0, 0.99, 0.1, "width of the silver-lining lobe") \
  X(light, powder, Number, "powder", "", 0, 1, 0.6, "strength of the powdered-sugar darkening") \
  X(light, ambient, Number, "ambient", "x", 0, 4, 1, "sky light on the clouds") \
  X(light, ambient_occlusion, Number, "ambient occlusion", "x", 0, 4, 1, "how much the cloud around a sample hides the sky from it: sky light times exp(-k tau), tau the optical depth toward the sun; 0 the unoccluded sky (docs/quality.md)") \
  X(light, precipitation_absorption, Number, "rain absorption", "x", 0, 10, 3, "extra absorption per unit precipitation (darker rain clouds)") \
  X(light, multiple_scattering, Number, "multiple scattering", "x", 0, 8, 0, "an extra isotropic lobe of multiply-scattered light (the model before the octaves used 2); the reference measures it too bright in shadowed bases (docs/quality.md)") \
  X(light, soft_beer, Number, "soft Beer term", "x", 0, 1, 0, "weight of Schneider's soft second Beer term in single scattering (1: the thesis's model); the octaves stand for that light instead") \
  X(light, normalised_phase, Switch, "normalised phase", "on/off", 0, 1, 1, "scale the dual-lobe phase to integrate to 1, as the path-traced reference does (off: 30% brighter with the shipped lobes)") \
  X(light, octaves, Integer, "octaves", "", 1, 8, 3, "multiple-scattering octaves (Wrenninge 2013); 1 is single scattering only") \
  X(light, octave_extinction, Number, "octave extinction", "a", 0, 1, 0.25, "octave i sees the optical depth toward the sun times a^i (light that scattered more got deeper); at most light.octave_contribution") \
  X(light, octave_contribution, Number, "octave contribution", "b", 0, 1, 0.5, "octave i adds b^i of the single-scattered light") \
  X(light, octave_eccentricity, Number, "octave eccentricity", "c", 0, 1, 0.2, "octave i's phase lobes have c^i of the eccentricity (multiply scattered light is more isotropic)") \
  X(light, cone_length_m, Number, "light cone length", "m", 50, 5000, 600, "length of the light cone toward the sun")

#define NIMBUS_SCENE_KEYS_march(X) \
  X(march, min_steps, Integer, "min steps", "", 4, 512, 36, "steps of the shortest (zenith) rays") \
  X(march, max_steps, Integer, "max steps", "", 8, 1024, 96, "steps of the longest (horizon) rays") \
  X(march, max_distance_km, Number, "max distance", "km", 5, 400, 60, "rays stop marching after this distance") \
  X(march, end_transmittance, Number, "end transmittance", "", 0.001, 0.2, 0.05, "early termination: a ray ends once this little light gets through, the light it would still gather taken to be like the light so far; lower is slower and closer to the converged picture") \
  X(march, jitter, Switch, "jitter", "on/off", 0, 1, true, "Halton-jitter the ray start per frame")

#define NIMBUS_SCENE_KEYS_cirrus(X) \
  X(cirrus, coverage, Number, "coverage", "", 0, 1, 0, "coverage of the high cirrus layer") \
  X(cirrus, altitude_km, Number, "altitude", "km", 5, 15, 9, "height of the cirrus layer") \
  X(cirrus, period_km, Number, "period", "km", 2, 200, 25, "tile size of the cirrus texture")

#define NIMBUS_SCENE_KEYS_sky(X) \
  X(sky, model, Choice, "sky model", "atmosphere|preetham", 0, 0, "atmosphere", "the sky's model: atmosphere (Hillaire's LUTs, lights everything) or preetham (the Perez/Preetham analytic daylight sky of sky.turbidity, for the sky's colour only; to compare)") \
  X(sky, ground_albedo, Number, "ground albedo", "", 0, 1, 0.035, "brightness of the ground/ocean below the horizon (also lights the sky from below)") \
  X(sky, turbidity, Number, "turbidity", "", 1, 10, 1.6, "haze: 1 pure air, 1.6 clear (about 70 km visibility), 3 hazy, 10 thick haze; sets the aerosols (Mie)") \
  X(sky, ozone, Number, "ozone", "x", 0, 3, 1, "ozone relative to Earth's (keeps the twilight zenith blue)") \
  X(sky, planet_radius_km, Number, "planet radius", "km", 6000, 6800, 6371, "radius of the planet under the atmosphere (Earth-like range: the cloud shell keeps Earth's)")

// The thesis's optimisations [7.1-7.4] and Nimbus's light volume; shared/gpu_params.h
// (NIMBUS_SWITCHES) maps each to its shader flag and its benchmark row. The occupied band is
// the CPU's alone (renderer/occupied_band.h: it narrows the heights the march crosses).
#define NIMBUS_SCENE_KEYS_optimise(X) \
  X(optimise, early_termination, Switch, "early termination", "on/off", 0, 1, true, "stop a ray once transmittance < 0.01") \
  X(optimise, adaptive_steps, Switch, "adaptive steps", "on/off", 0, 1, true, "step count by ray length (min to max steps)") \
  X(optimise, empty_space_skipping, Switch, "empty-space skipping", "on/off", 0, 1, true, "double the step in empty space, step back on a hit") \
  X(optimise, cheap_sampling, Switch, "cheap sampling", "on/off", 0, 1, true, "skip the detail noise where the base is empty") \
  X(optimise, cheap_lighting, Switch, "cheap lighting", "on/off", 0, 1, true, "march toward the sun only inside cloud") \
  X(optimise, light_volume, Switch, "light volume", "on/off", 0, 1, false, "read most of the light cone from a volume baked once per frame around the camera (faster, softer light)") \
  X(optimise, occupied_band, Switch, "occupied band", "on/off", 0, 1, true, "with a genus profile table, march only the heights of the shell where its genera can put cloud")

#define NIMBUS_SCENE_KEYS_temporal(X) \
  X(temporal, enabled, Switch, "enabled", "on/off", 0, 1, true, "trace a quarter of the pixels per frame and reproject the rest") \
  X(temporal, block, Integer, "block", "pixels", 2, 4, 2, "with temporal on, one pixel of each block x block square is traced per frame: 2 or 4") \
  X(temporal, blend, Number, "blend", "", 0.02, 1, 0.1, "smallest weight of a new sample in a pixel's running mean") \
  X(temporal, clip_sigma, Number, "clip box", "sigmas", 0.5, 8, 2.5, "history is clipped to the mean +- this many deviations of the new samples nearby")

#define NIMBUS_SCENE_KEYS_god_rays(X) \
  X(god_rays, enabled, Switch, "enabled", "on/off", 0, 1, true, "crepuscular rays: cloud shadows in the sunlit air along each view ray (volumetric, from the cloud shadow map)") \
  X(god_rays, strength, Number, "strength", "x", 0, 4, 1, "how much of the shadowed air's sunlight the shadows take away (1 physical, more exaggerates the shafts)") \
  X(god_rays, samples, Integer, "samples", "", 4, 128, 32, "samples along each view ray below the cloud tops")

#define NIMBUS_SCENE_KEYS_tonemap(X) \
  X(tonemap, exposure, Number, "exposure", "x", 0.01, 100, 1, "linear exposure before the filmic curve") \
  X(tonemap, auto_exposure, Switch, "auto exposure", "on/off", 0, 1, true, "brighten twilight skies (darker than with the sun ~6 degrees up) as a camera would, up to x1000")

// Thunderstorm lightning (renderer/lightning.h): up to 4 bolts, each a point light inside the
// cloud that flashes at seeded times; off by default.
#define NIMBUS_SCENE_KEYS_lightning(X) \
  X(lightning, enabled, Switch, "enabled", "on/off", 0, 1, false, "lightning flashes inside the storm cell (4 bolts at most, seeded)") \
  X(lightning, rate_per_min, Number, "rate", "flashes/min", 0.1, 240, 12, "mean flashes per minute, all bolts together") \
  X(lightning, intensity, Number, "intensity", "", 0, 2000, 40, "flash irradiance 1 km from a bolt, at the flash's peak (scene units: the sun's is sun.intensity)") \
  X(lightning, temperature_k, Number, "colour temperature", "K", 3000, 30000, 8000, "colour of the flash as a black body's (a bolt's channel is ~8000 K and more: blue-white)") \
  X(lightning, seed, Integer, "seed", "", 0, 1000000, 1, "seed of the strike times, flickers and positions") \
  X(lightning, east_km, Number, "cell east", "km", -1000, 1000, 0, "storm cell centre east of the origin (bolts strike within lightning.radius_km of it)") \
  X(lightning, north_km, Number, "cell north", "km", -1000, 1000, 10, "storm cell centre north of the origin") \
  X(lightning, radius_km, Number, "cell radius", "km", 0, 50, 4, "bolts strike within this distance of the cell centre")

// The groups in documentation order: GROUP(group, StructName, "panel title") is the member
// Scene::group of type Scene::StructName with the rows of NIMBUS_SCENE_KEYS_group; TOP(group,
// "panel title") puts its rows' members on Scene itself (the key is then just the member).
#define NIMBUS_SCENE_GROUPS(GROUP, TOP) \
  GROUP(camera, Camera, "Camera") \
  GROUP(path, Path, "Camera path") \
  GROUP(sun, Sun, "Sun") \
  TOP(time, "Time") \
  GROUP(wind, Wind, "Wind") \
  GROUP(clouds, Clouds, "Clouds") \
  GROUP(noise, Noise, "Noise") \
  GROUP(weather, Weather, "Weather map") \
  GROUP(light, Light, "Lighting") \
  GROUP(march, March, "Ray march") \
  GROUP(cirrus, Cirrus, "Cirrus") \
  GROUP(sky, Sky, "Sky") \
  GROUP(optimise, Optimise, "Optimisations") \
  GROUP(temporal, Temporal, "Temporal") \
  GROUP(god_rays, GodRays, "God rays") \
  GROUP(lightning, Lightning, "Lightning") \
  GROUP(tonemap, Tonemap, "Tonemap")
// clang-format on

#endif
