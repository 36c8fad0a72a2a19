// 8-bit images of a Frame: tone mapping, PNG encoding (stb_image_write, into memory so that
// the CLI writes atomically), difference statistics, the amplified heat map with its legend,
// the side-by-side composite and a downscaler.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace brdf::scene {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 bytes a pixel, row-major, top row first
  Image() = default;
  Image(int w, int h, std::uint8_t fill = 0)
      : width(w), height(h), rgb(3 * std::size_t(w) * h, fill) {}
  std::uint8_t* at(int x, int y) { return &rgb[3 * (std::size_t(y) * width + x)]; }
  const std::uint8_t* at(int x, int y) const { return &rgb[3 * (std::size_t(y) * width + x)]; }
  bool operator==(const Image& o) const {
    return width == o.width && height == o.height && rgb == o.rgb;
  }
};

/// Linear RGB -> clamp to [0, 1] -> sRGB transfer curve -> nearest 8-bit code (exact: the
/// code is chosen by comparing against the 255 decision levels, no lookup-table rounding).
Image tone_map(const std::vector<float>& linear, int width, int height);
std::uint8_t srgb8(double linear);

/// The PNG file's bytes.
std::string encode_png(const Image& img);

/// 8-bit difference of two images of equal size. A pixel's difference is the largest of its
/// three channel differences; PSNR is over all channels (infinite when identical).
struct DiffStats {
  int max = 0;
  double mean = 0;             ///< mean over all channels of all pixels
  double psnr_db = 0;          ///< +inf when the images are identical
  int max_x = -1, max_y = -1;  ///< the first pixel (row-major) with the largest difference
  std::uint64_t pixels_differing = 0;
  double share_differing = 0;
  std::vector<std::uint64_t> histogram;  ///< pixels by their difference, 0..255
};
DiffStats diff_stats(const Image& a, const Image& b);

/// The colour-bar scale of the heat maps: the smallest power of 2 >= max(4, max_diff).
int heat_scale(int max_diff);
/// Heat map of |a - b| (largest channel difference per pixel), amplified on a square-root scale
/// so that a 1-level difference is visible next to a 60-level one: colour = palette(sqrt(d/scale)).
/// Identical pixels are black.
Image heat_map(const Image& a, const Image& b, int scale);
/// A strip `width` wide with the colour bar of heat_map(scale), tick labels and a title.
Image heat_legend(int width, int scale, const std::string& title);

/// Draws text with a built-in bitmap font (stb_easy_font), each font pixel `scale` pixels.
void draw_text(Image& img, int x, int y, const std::string& text, int scale,
               const std::uint8_t rgb[3]);
int text_width(const std::string& text, int scale);
int text_height(int scale);

/// Pastes `src` into `dst` at (x, y) (clipped).
void blit(Image& dst, const Image& src, int x, int y);
/// Puts a caption bar above `img`.
Image captioned(const Image& img, const std::string& caption);
/// Panels in a grid of `cols` columns (panels of one row share a height), with `footer` below.
Image grid(const std::vector<Image>& panels, int cols, const Image& footer, int gap = 4);
/// Area-correct downscale (sRGB-aware) to `width` pixels wide, aspect kept.
Image resize_to_width(const Image& img, int width);

}  // namespace brdf::scene
