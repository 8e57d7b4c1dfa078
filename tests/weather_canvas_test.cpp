// The painter's canvas: a dab moves the texels under the brush toward the brush's value, in its
// channel only, harder at the centre than at a soft rim, nothing outside; it wraps at the edges
// (the map tiles); undo puts the map back stroke by stroke.
#include <gtest/gtest.h>

#include "ui/weather_canvas.h"

namespace nimbus {
namespace {

Rgba8Image grey(uint32_t size) {
  return {size, size, std::vector<uint8_t>(size_t(size) * size * 4, 100)};
}

uint8_t at(const WeatherCanvas& c, int x, int y, int channel) {
  return c.map().pixels[(size_t(y) * c.map().width + size_t(x)) * 4 + size_t(channel)];
}

TEST(WeatherCanvas, ADabPaintsUnderTheBrushOnly) {
  WeatherCanvas c;
  c.reset(grey(64));
  c.begin_stroke();
  c.dab(0.5f, 0.5f, {.channel = 1, .radius = 8, .strength = 1, .softness = 0.5f, .value = 1});
  c.end_stroke();
  EXPECT_EQ(at(c, 32, 32, 1), 255);  // the centre: all the way
  EXPECT_EQ(at(c, 32, 32, 0), 100);  // other channels untouched
  EXPECT_EQ(at(c, 32, 32, 2), 100);
  const uint8_t rim = at(c, 32 + 6, 32, 1);  // the soft edge: part of the way
  EXPECT_GT(rim, 100);
  EXPECT_LT(rim, 255);
  EXPECT_EQ(at(c, 32 + 9, 32, 1), 100);  // outside the radius
  EXPECT_EQ(at(c, 0, 0, 1), 100);
}

TEST(WeatherCanvas, HardBrushesAndWeakStrokes) {
  WeatherCanvas c;
  c.reset(grey(64));
  c.dab(0.5f, 0.5f, {.channel = 0, .radius = 8, .strength = 1, .softness = 0, .value = 0});
  EXPECT_EQ(at(c, 32 + 7, 32, 0), 0);  // a hard edge paints fully to the rim
  c.dab(0.25f, 0.25f, {.channel = 0, .radius = 4, .strength = 0.5f, .softness = 0, .value = 0});
  EXPECT_EQ(at(c, 16, 16, 0), 50);  // half way from 100 to 0
}

TEST(WeatherCanvas, BrushesWrapAroundTheTilingMap) {
  WeatherCanvas c;
  c.reset(grey(64));
  c.dab(0, 0, {.channel = 2, .radius = 4, .strength = 1, .softness = 0, .value = 1});
  EXPECT_EQ(at(c, 0, 0, 2), 255);
  EXPECT_EQ(at(c, 63, 63, 2), 255);
  EXPECT_EQ(at(c, 32, 32, 2), 100);
}

TEST(WeatherCanvas, UndoGoesBackStrokeByStroke) {
  WeatherCanvas c;
  c.reset(grey(32));
  const std::vector<uint8_t> original = c.map().pixels;
  EXPECT_FALSE(c.undo());
  c.begin_stroke();
  c.dab(0.5f, 0.5f, {});
  c.dab(0.6f, 0.5f, {});
  c.end_stroke();
  const std::vector<uint8_t> one = c.map().pixels;
  c.begin_stroke();
  c.dab(0.2f, 0.2f, {});
  c.end_stroke();
  EXPECT_NE(c.map().pixels, one);
  const uint64_t before = c.generation();
  EXPECT_TRUE(c.undo());
  EXPECT_GT(c.generation(), before);
  EXPECT_EQ(c.map().pixels, one);
  EXPECT_TRUE(c.undo());
  EXPECT_EQ(c.map().pixels, original);
  EXPECT_FALSE(c.undo());
}

}  // namespace
}  // namespace nimbus
