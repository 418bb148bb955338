#include "chromaplan/views/backend/render_context.hpp"

#include "chromaplan/color/file_io.hpp"

#include <GL/gl.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace cp::views {

RgbaImage RenderContext::readPixels() const {
  RgbaImage img;
  img.width = framebufferWidth();
  img.height = framebufferHeight();
  img.pixels.resize(static_cast<size_t>(img.width) * img.height * 4);
  std::vector<uint8_t> raw(img.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(headless() ? GL_FRONT : GL_BACK);
  glReadPixels(0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  const size_t row = static_cast<size_t>(img.width) * 4;
  for (int y = 0; y < img.height; ++y)
    std::copy_n(raw.data() + (img.height - 1 - y) * row, row, img.pixels.data() + y * row);
  return img;
}

void writePngAtomic(const RgbaImage& img, const std::string& path) {
  if (img.width <= 0 || img.height <= 0) throw std::runtime_error("writePngAtomic: empty image");
  cv::Mat rgba(img.height, img.width, CV_8UC4, const_cast<uint8_t*>(img.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  color::writeImageFile(path, bgr);
}

}  // namespace cp::views
