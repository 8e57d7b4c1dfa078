// The demo's plot of the scene's cloud-genus profiles (clouds.profiles, io/cloud_profiles.h): a
// line per genus of its height gradient over relative height in the shell, as the LUT holds it.
#pragma once

#include "io/scene.h"

namespace nimbus {

// Draws a "Cloud profiles" header inside the current ImGui window. The table is read again only
// when clouds.profiles or the scene's folder change; a bad one shows its error line instead.
void draw_profile_plot(const Scene& scene);

}  // namespace nimbus
