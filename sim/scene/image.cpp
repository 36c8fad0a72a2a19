#include "sim/scene/image.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

// The stb implementations live in this file only.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_RESIZE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_easy_font.h>
#include <stb/stb_image_resize.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace brdf::scene {

namespace {

double srgb_decode(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// levels[k]: the smallest linear value whose sRGB code is k + 1 (round half up of 255 * srgb).
const std::array<double, 255>& decision_levels() {
  static const std::array<double, 255> lv = [] {
    std::array<double, 255> a{};
    for (int k = 0; k < 255; ++k) a[k] = srgb_decode((k + 0.5) / 255.0);
    return a;
  }();
  return lv;
}

// An inferno-like perceptual palette (after matplotlib's), u in [0, 1].
std::array<std::uint8_t, 3> palette(double u) {
  static const double key[][3] = {{0, 0, 4},      {22, 11, 57},   {66, 10, 104},  {106, 23, 110},
                                  {147, 38, 103}, {188, 55, 84},  {221, 81, 58},  {243, 120, 25},
                                  {252, 165, 10}, {246, 215, 70}, {252, 255, 164}};
  u = std::clamp(u, 0.0, 1.0) * 10.0;
  const int i = std::min(9, static_cast<int>(u));
  const double f = u - i;
  std::array<std::uint8_t, 3> c{};
  for (int ch = 0; ch < 3; ++ch) {
    c[ch] = static_cast<std::uint8_t>(std::lround(key[i][ch] + f * (key[i + 1][ch] - key[i][ch])));
  }
  return c;
}

int pixel_diff(const Image& a, const Image& b, std::size_t p) {
  int d = 0;
  for (int ch = 0; ch < 3; ++ch)
    d = std::max(d, std::abs(int(a.rgb[3 * p + ch]) - int(b.rgb[3 * p + ch])));
  return d;
}

void check_same_size(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("images differ in size");
}

void fill_rect(Image& img, int x0, int y0, int x1, int y1, const std::uint8_t rgb[3]) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, img.width), y1 = std::min(y1, img.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) std::copy(rgb, rgb + 3, img.at(x, y));
}

}  // namespace

std::uint8_t srgb8(double linear) {
  const auto& lv = decision_levels();
  if (!(linear > 0)) return 0;  // also NaN
  return static_cast<std::uint8_t>(std::upper_bound(lv.begin(), lv.end(), linear) - lv.begin());
}

Image tone_map(const std::vector<float>& linear, int width, int height) {
  Image img(width, height);
  if (linear.size() != img.rgb.size()) throw std::invalid_argument("tone_map: size mismatch");
  for (std::size_t k = 0; k < linear.size(); ++k) img.rgb[k] = srgb8(linear[k]);
  return img;
}

std::string encode_png(const Image& img) {
  std::string out;
  auto sink = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data),
                                           static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(sink, &out, img.width, img.height, 3, img.rgb.data(),
                              3 * img.width)) {
    throw std::runtime_error("PNG encoding failed");
  }
  return out;
}

DiffStats diff_stats(const Image& a, const Image& b) {
  check_same_size(a, b);
  DiffStats s;
  s.histogram.assign(256, 0);
  double sum = 0, sq = 0;
  const std::size_t npix = std::size_t(a.width) * a.height;
  for (std::size_t p = 0; p < npix; ++p) {
    for (int ch = 0; ch < 3; ++ch) {
      const int d = std::abs(int(a.rgb[3 * p + ch]) - int(b.rgb[3 * p + ch]));
      sum += d;
      sq += double(d) * d;
    }
    const int d = pixel_diff(a, b, p);
    if (d > s.max) {
      s.max = d;
      s.max_x = static_cast<int>(p % a.width);
      s.max_y = static_cast<int>(p / a.width);
    }
    ++s.histogram[d];
    if (d != 0) ++s.pixels_differing;
  }
  const double n = 3.0 * static_cast<double>(npix);
  s.mean = npix ? sum / n : 0;
  const double mse = npix ? sq / n : 0;
  s.psnr_db =
      mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  s.share_differing =
      npix ? static_cast<double>(s.pixels_differing) / static_cast<double>(npix) : 0;
  return s;
}

int heat_scale(int max_diff) {
  int s = 4;
  while (s < max_diff && s < 256) s *= 2;
  return s;
}

Image heat_map(const Image& a, const Image& b, int scale) {
  check_same_size(a, b);
  Image h(a.width, a.height);
  for (std::size_t p = 0; p < std::size_t(a.width) * a.height; ++p) {
    const int d = pixel_diff(a, b, p);
    if (d == 0) continue;
    const auto c = palette(std::sqrt(std::min(1.0, double(d) / scale)));
    std::copy(c.begin(), c.end(), &h.rgb[3 * p]);
  }
  return h;
}

int text_height(int scale) { return 12 * scale; }

int text_width(const std::string& text, int scale) {
  std::string t = text;
  return stb_easy_font_width(t.data()) * scale;
}

void draw_text(Image& img, int x, int y, const std::string& text, int scale,
               const std::uint8_t rgb[3]) {
  std::string t = text;
  std::vector<float> buf(70 * (t.size() + 1) * 4);  // about 270 bytes a character
  const int quads =
      stb_easy_font_print(0, 0, t.data(), nullptr, buf.data(), static_cast<int>(buf.size() * 4));
  for (int q = 0; q < quads; ++q) {
    const float* v = &buf[q * 16];  // 4 vertices of 16 bytes: x, y, z, colour
    const float qx0 = std::min(v[0], v[8]), qy0 = std::min(v[1], v[9]);
    const float qx1 = std::max(v[0], v[8]), qy1 = std::max(v[1], v[9]);
    fill_rect(img, x + int(std::lround(qx0 * scale)), y + int(std::lround(qy0 * scale)),
              x + int(std::lround(qx1 * scale)), y + int(std::lround(qy1 * scale)), rgb);
  }
}

Image heat_legend(int width, int scale, const std::string& title) {
  const int s = std::max(1, width / 640);
  const int pad = 4 * s;
  const int bar_h = 10 * s;
  const int th = text_height(s);
  Image img(width, pad + th + pad + bar_h + 2 * s + th + pad, 24);
  const std::uint8_t white[3] = {235, 235, 235};
  draw_text(img, (width - text_width(title, s)) / 2, pad, title, s, white);
  const int bx0 = width / 10, bx1 = width - width / 10, by = pad + th + pad;
  for (int x = bx0; x < bx1; ++x) {
    const double u = double(x - bx0) / std::max(1, bx1 - bx0 - 1);
    const auto c = palette(u);
    fill_rect(img, x, by, x + 1, by + bar_h, c.data());
  }
  std::vector<int> ticks = {0};
  for (int v = 1; v <= scale; v *= 4) ticks.push_back(v);
  if (ticks.back() != scale) ticks.push_back(scale);
  for (int v : ticks) {
    const int x = bx0 + int(std::lround(std::sqrt(double(v) / scale) * (bx1 - bx0 - 1)));
    fill_rect(img, x - s / 2, by + bar_h, x - s / 2 + std::max(1, s), by + bar_h + 2 * s, white);
    const std::string lbl = std::to_string(v);
    const int w = text_width(lbl, s);
    draw_text(img, std::clamp(x - (v == 0 ? 0 : w / 2), 0, width - w), by + bar_h + 3 * s, lbl, s,
              white);
  }
  return img;
}

void blit(Image& dst, const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    const int dy = y0 + y;
    if (dy < 0 || dy >= dst.height) continue;
    for (int x = 0; x < src.width; ++x) {
      const int dx = x0 + x;
      if (dx < 0 || dx >= dst.width) continue;
      std::copy(src.at(x, y), src.at(x, y) + 3, dst.at(dx, dy));
    }
  }
}

Image captioned(const Image& img, const std::string& caption) {
  const int s = std::max(1, img.width / 480);
  const int pad = 4 * s;
  const int bar = text_height(s) + pad;
  Image out(img.width, img.height + bar, 40);
  const std::uint8_t white[3] = {235, 235, 235};
  draw_text(out, pad, pad, caption, s, white);
  blit(out, img, 0, bar);
  return out;
}

Image grid(const std::vector<Image>& panels, int cols, const Image& footer, int gap) {
  const int rows = (static_cast<int>(panels.size()) + cols - 1) / cols;
  std::vector<int> cw(cols, 0), rh(rows, 0);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    cw[k % cols] = std::max(cw[k % cols], panels[k].width);
    rh[k / cols] = std::max(rh[k / cols], panels[k].height);
  }
  int w = gap, h = gap;
  for (int c : cw) w += c + gap;
  for (int r : rh) h += r + gap;
  if (footer.width > 0) h += footer.height + gap;
  Image out(std::max(w, footer.width), h, 24);
  int y = gap;
  for (int r = 0; r < rows; ++r) {
    int x = gap;
    for (int c = 0; c < cols; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * cols + c;
      if (k < panels.size()) blit(out, panels[k], x, y);
      x += cw[c] + gap;
    }
    y += rh[r] + gap;
  }
  if (footer.width > 0) blit(out, footer, (out.width - footer.width) / 2, y);
  return out;
}

Image resize_to_width(const Image& img, int width) {
  if (width <= 0 || width == img.width) return img;
  const int height =
      std::max(1, static_cast<int>(std::lround(double(img.height) * width / img.width)));
  Image out(width, height);
  if (!stbir_resize_uint8_srgb(img.rgb.data(), img.width, img.height, 0, out.rgb.data(), width,
                               height, 0, 3, STBIR_ALPHA_CHANNEL_NONE, 0)) {
    throw std::runtime_error("image resize failed");
  }
  return out;
}

}  // namespace brdf::scene
