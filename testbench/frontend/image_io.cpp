#include "frontend/image_io.h"

#include <png.h>

#include <ImfArray.h>
#include <ImfRgbaFile.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <unistd.h>

#include "golden/error.h"
#include "support/atomic_file.h"

namespace ppconv {
void write_exr(const Image& img, const std::string& path) { commit(write_exr_staged(img, path), path); }

std::string write_exr_staged(const Image& img, const std::string& path) {
  const std::string tmp = temp_name(path);
  try {
    Imf::Array2D<Imf::Rgba> px(img.height, img.width);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const auto& p = img.at(x, y);
        px[y][x] = Imf::Rgba(p[0], p[1], p[2], p[3]);
      }
    Imf::RgbaOutputFile out(tmp.c_str(), img.width, img.height, Imf::WRITE_RGBA);
    out.setFrameBuffer(&px[0][0], 1, img.width);
    out.writePixels(img.height);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  return tmp;
}

Image read_exr(const std::string& path) {
  try {
    Imf::RgbaInputFile in(path.c_str());
    const auto dw = in.dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    Imf::Array2D<Imf::Rgba> px(h, w);
    in.setFrameBuffer(&px[0][0] - dw.min.x - dw.min.y * w, 1, w);
    in.readPixels(dw.min.y, dw.max.y);
    Image img(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) img.at(x, y) = {px[y][x].r, px[y][x].g, px[y][x].b, px[y][x].a};
    return img;
  } catch (const std::exception& e) {
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    throw InputError(path, "image", "cannot read OpenEXR file (" + what + ")");
  }
}

void write_png(const Image& img, const std::string& path) { commit(write_png_staged(img, path), path); }

std::string write_png_staged(const Image& img, const std::string& path) {
  const std::string tmp = temp_name(path);
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path);
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  std::vector<png_byte> row(size_t(img.width) * 3);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double v = std::clamp(double(img.at(x, y)[c]), 0.0, 1.0);
        const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
        row[size_t(x) * 3 + c] = static_cast<png_byte>(std::lround(s * 255));
      }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
  return tmp;
}

}  // namespace ppconv
