// ppconv — image files: OpenEXR (linear float RGBA, the outputs) and PNG previews.
// Writers go through a temporary name and rename, so that no partial file is left behind.
#pragma once
#include <string>

#include "golden/image.h"

namespace ppconv {

void write_exr(const Image& img, const std::string& path);
Image read_exr(const std::string& path);  // throws InputError(path, "image", ...)
// 8-bit sRGB-encoded preview over black (premultiplied colour, alpha dropped).
void write_png(const Image& img, const std::string& path);
// The same to path's temporary name, returned (support/atomic_file.h commit() publishes it).
std::string write_exr_staged(const Image& img, const std::string& path);
std::string write_png_staged(const Image& img, const std::string& path);

}  // namespace ppconv
