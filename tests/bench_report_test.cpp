// The parts of nimbus bench's report that are arithmetic (timing/bench_report.h), on numbers
// made up here: the fetch-rate fraction, a pass's median, the memory table. No GPU.
#include <gtest/gtest.h>

#include "timing/bench_report.h"

namespace nimbus {
namespace {

TEST(BenchReport, FractionIsTheCloudPassRateOverTheFastestProbe) {
  FetchProbeResult probe{.coherent = {1'000'000, 20.0},
                         .cached = {1'000'000, 10.0},
                         .random = {1'000'000, 40.0},
                         .plane = {1'000'000, 5.0},
                         .plane_texture = "256x256 rgba8"};
  EXPECT_DOUBLE_EQ(probe.coherent.per_second(), 5e7);
  EXPECT_DOUBLE_EQ(probe.random.per_second(), 2.5e7);
  EXPECT_DOUBLE_EQ(probe.limit(), 1e8);  // the fastest variant
  gpu::CloudCounters c{};
  c.steps = 100;
  c.density_samples = 1000;
  c.cheap_samples = 500;
  c.light_samples = 300;
  c.volume_samples = 500;
  FetchRate r = fetch_rate(c, 5.0, probe);  // 3000 3D fetches in 5 ms: 6e5 a second
  EXPECT_EQ(r.fetches_3d, 3000u);
  EXPECT_EQ(r.fetches_2d, 1400u);
  EXPECT_DOUBLE_EQ(r.per_second, 6e5);
  EXPECT_DOUBLE_EQ(r.fraction, 6e-3);
  // 3000 fetches at 1e8/s (30 us) and 1400 at 2e8/s (7 us) of 5 ms: 0.74%.
  EXPECT_DOUBLE_EQ(r.fetch_time_share, (3000 / 1e8 + 1400 / 2e8) / 5e-3);
  FetchRateTable table{{"all"}, {"horizon"}, {{r}}};
  const std::string md = fetch_rate_markdown(probe, table);
  EXPECT_NE(md.find("| all | horizon | 5.00 | 3000 | 1400 | 600 k | 0.6% | 0.7% |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 2D: coherent walks, level 0 (256x256 rgba8) | 1000000 | 5.000 | 200 M |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 10.000 | 100 M |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 20.000 | 50 M |"), std::string::npos) << md;
}

// A cell measured with its fetches twice: the extra time over the same round's cloud time is
// the in-place share, and the fraction over it the fetch-bound ceiling. A second run that took
// no longer, or under 5% longer, prices nothing; cells not measured add no section.
TEST(BenchReport, TheCeilingIsTheFractionOverTheFetchesShareInPlace) {
  FetchProbeResult probe{.coherent = {1'000'000, 10.0}, .plane = {1'000'000, 5.0}};
  gpu::CloudCounters c{};
  c.steps = 100;
  c.density_samples = 1000;  // 2000 3D fetches in 4 ms at a limit of 1e8/s: a fraction of 0.5%
  FetchRate not_priced = fetch_rate(c, 4.0, probe);
  EXPECT_EQ(not_priced.pricing.twice_ms, 0.0);
  EXPECT_EQ(not_priced.in_place_share, 0.0);
  EXPECT_EQ(not_priced.fetch_bound_ceiling, 0.0);
  // The fetches take 1 of the 4 ms; the round priced took 4.0 ms once, as did the cell's own.
  FetchRate r = fetch_rate(c, 4.0, probe, {4.0, 5.0});
  EXPECT_DOUBLE_EQ(r.fraction, 0.005);
  EXPECT_DOUBLE_EQ(r.pricing.twice_ms, 5.0);
  EXPECT_DOUBLE_EQ(r.in_place_share, 0.25);
  EXPECT_DOUBLE_EQ(r.fetch_bound_ceiling, 0.02);
  FetchRate noise = fetch_rate(c, 4.0, probe, {4.0, 3.9});  // the machine sped up in between
  EXPECT_EQ(noise.in_place_share, 0.0);
  EXPECT_EQ(noise.fetch_bound_ceiling, 0.0);
  // 2.5% more is within the noise (k_min_in_place_share): a ceiling of 20% would be made up.
  EXPECT_EQ(fetch_rate(c, 4.0, probe, {4.0, 4.1}).fetch_bound_ceiling, 0.0);
  EXPECT_NEAR(fetch_rate(c, 4.0, probe, {4.0, 4.25}).in_place_share, 0.0625, 1e-12);
  // The share is the priced round's own; the fraction the cell's (here a faster round's).
  FetchRate other_round = fetch_rate(c, 4.0, probe, {5.0, 6.0});
  EXPECT_DOUBLE_EQ(other_round.in_place_share, 0.2);
  EXPECT_DOUBLE_EQ(other_round.fetch_bound_ceiling, 0.005 / 0.2);

  const std::string plain =
      fetch_rate_markdown(probe, FetchRateTable{{"all"}, {"horizon"}, {{not_priced}}});
  EXPECT_EQ(plain.find("cost in place"), std::string::npos) << plain;
  FetchRateTable lightning{{"all"}, {"horizon"}, {{not_priced}}};
  lightning.unpriced = "lightning is on.";
  const std::string says = fetch_rate_markdown(probe, lightning);
  EXPECT_NE(says.find("The fetches were not priced in place: lightning is on."), std::string::npos)
      << says;
  const std::string md = fetch_rate_markdown(
      probe, FetchRateTable{
                 {"none", "all"}, {"horizon", "zenith"}, {{not_priced, not_priced}, {r, noise}}});
  EXPECT_NE(md.find("### What the fetches cost in place"), std::string::npos) << md;
  EXPECT_NE(md.find("| all | horizon | 4.00 | 5.00 | 25.0% | 0.5% | 2.0% |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| all | zenith | 4.00 | 3.90 | under 5% | 0.5% | - |"), std::string::npos)
      << md;
  EXPECT_EQ(md.find("| none | horizon | 4.00 | 0.00 |"), std::string::npos) << "not measured";
  const std::string svg = fetch_fraction_svg(FetchRateTable{
      {"none", "all"}, {"horizon", "zenith"}, {{not_priced, not_priced}, {r, noise}}});
  EXPECT_NE(svg.find("all, horizon: fetch-bound ceiling 2.0%"), std::string::npos) << svg;
  EXPECT_EQ(svg.find("zenith: fetch-bound ceiling"), std::string::npos) << svg;
}

TEST(BenchReport, PassMedianSumsThePassesOfAPrefixPerFrame) {
  ProfileResult p;
  for (double ms : {3.0, 1.0, 2.0}) {
    FrameTiming f;
    f.passes = {{0, "sky", 0, 9.0, 0},
                {1, "cloud trace (quarter)", 0, ms, 0},
                {2, "cloud trace extra", 0, 1.0, 0}};
    p.frames.push_back(f);
  }
  EXPECT_DOUBLE_EQ(pass_median_ms(p, {"cloud trace"}), 3.0);  // median of 4, 2, 3
  EXPECT_DOUBLE_EQ(pass_median_ms(p, {"sky"}), 9.0);
  EXPECT_DOUBLE_EQ(pass_median_ms(p, {"cloud trace", "sky"}), 12.0);  // 13, 11, 12
  EXPECT_DOUBLE_EQ(pass_median_ms(p, {"no such pass"}), 0.0);
}

TEST(BenchReport, MemoryTableRowsAddUp) {
  MemoryFigures m{.transient = 1048576,
                  .transient_unaliased = 2 * 1048576,
                  .history = 524288,
                  .persistent = 3 * 1048576,
                  .host = 524288};
  EXPECT_EQ(m.total(), 5u * 1048576);
  const std::string md = memory_markdown({{320, 180}}, {m});
  EXPECT_NE(md.find("| 320x180 | 1.00 | 2.00 | 0.50 | 3.00 | 0.50 | 5.00 |"), std::string::npos)
      << md;
  EXPECT_EQ(memory_csv({{320, 180}}, {m}),
            "width,height,transient_bytes,transient_unaliased_bytes,history_bytes,persistent_bytes,"
            "host_bytes,total_bytes\n320,180,1048576,2097152,524288,3145728,524288,5242880\n");
}

}  // namespace
}  // namespace nimbus
