// nimbus compare A B: how far image B is from the reference A (EXR or PNG). Prints PSNR, RMSE,
// the largest error and two luminance errors, in linear or display space (timing/
// image_metrics.h says what each means); --diff writes a false-colour map of the error;
// --min-psnr turns a low PSNR into exit code 1 for scripts. Bad input exits 2 before anything is
// compared. Needs no GPU.
#include <cmath>
#include <cstdio>
#include <string>

#include "app/commands.h"
#include "io/image_reader.h"
#include "io/image_writer.h"
#include "timing/image_metrics.h"

namespace nimbus {
namespace {

RgbImage read(const std::string& path) {
  try {
    return read_rgb_image(path);
  } catch (const IoError& e) {
    throw InputError(e.what());
  }
}

const char* kind(const RgbImage& image) {
  return image.linear() ? "EXR, linear" : "PNG, sRGB";
}

}  // namespace

int run_compare(const CompareOptions& options) {
  const CompareSpace space =
      options.space == "display" ? CompareSpace::Display : CompareSpace::Linear;
  if (!options.diff.empty()) {
    try {
      if (check_output_path(options.diff) != ImageFileFormat::Png)
        throw InputError("--diff: '" + options.diff + "' must be a .png");
    } catch (const IoError& e) {
      throw InputError(std::string("--diff: ") + e.what());
    }
  }
  const RgbImage a = read(options.a), b = read(options.b);
  if (a.width != b.width || a.height != b.height)
    throw InputError("images differ in size: '" + options.a + "' is " + std::to_string(a.width) +
                     "x" + std::to_string(a.height) + ", '" + options.b + "' is " +
                     std::to_string(b.width) + "x" + std::to_string(b.height));
  const std::vector<float> va = to_compare_space(a, space, options.exposure);
  const std::vector<float> vb = to_compare_space(b, space, options.exposure);
  const double peak = options.peak > 0 ? options.peak : (space == CompareSpace::Display ? 1 : 0);
  const ImageMetrics m = compare_images(va, vb, peak);

  std::printf("A: %s (%ux%u, %s)\nB: %s (%ux%u, %s)\n", options.a.c_str(), a.width, a.height,
              kind(a), options.b.c_str(), b.width, b.height, kind(b));
  if (space == CompareSpace::Linear)
    std::printf("space: linear RGB, peak %.6g (%s)\n", m.peak,
                options.peak > 0 ? "--peak" : "the largest value of A");
  else
    std::printf(
        "space: display (sRGB in [0, 1]; EXR through the tonemap curve, exposure %g), "
        "peak %.6g\n",
        options.exposure, m.peak);
  if (m.identical())
    std::printf("PSNR: inf dB (identical)\n");
  else
    std::printf("PSNR: %.3f dB\n", m.psnr_db);
  std::printf(
      "RMSE: %.6g\nmax abs error: %.6g\nmean relative luminance error: %.6g\n"
      "mean abs log-luminance error: %.6g\n",
      m.rmse, m.max_abs, m.mean_relative_luminance, m.mean_abs_log_luminance);
  if (!options.diff.empty()) {
    const double scale = m.max_abs > 0 ? m.max_abs : 1.0;
    write_png(options.diff, a.width, a.height, error_heatmap(va, vb, scale));
    std::printf("diff: %s (white = error %.6g or more)\n", options.diff.c_str(), scale);
  }
  if (options.min_psnr >= 0 && !m.identical() && m.psnr_db < options.min_psnr) {
    std::fprintf(stderr, "nimbus: PSNR %.3f dB is below --min-psnr %g\n", m.psnr_db,
                 options.min_psnr);
    return k_exit_failure;
  }
  return k_exit_ok;
}

}  // namespace nimbus
