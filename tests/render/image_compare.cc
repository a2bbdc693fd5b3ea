#include "image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace avalon::testing {
namespace {

std::vector<double> Luma(const Frame& f) {
  std::vector<double> y(std::size_t(f.width) * std::size_t(f.height));
  for (int j = 0; j < f.height; ++j) {
    for (int i = 0; i < f.width; ++i) {
      const std::uint8_t* p = f.Pixel(i, j);
      // Rec. 601 luma.
      y[std::size_t(j) * std::size_t(f.width) + std::size_t(i)] =
          0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    }
  }
  return y;
}

}  // namespace

std::string ImageDifference::Describe() const {
  char text[128];
  std::snprintf(text, sizeof(text), "mean %.2f, p99 %.1f, max %.0f, SSIM %.4f", mean, p99, max,
                ssim);
  return text;
}

Frame Downsample(const Frame& frame, int factor) {
  Frame out;
  out.width = frame.width / factor;
  out.height = frame.height / factor;
  out.rgba.resize(std::size_t(out.width) * std::size_t(out.height) * 4);
  for (int j = 0; j < out.height; ++j) {
    for (int i = 0; i < out.width; ++i) {
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy) {
          for (int dx = 0; dx < factor; ++dx)
            sum += frame.Pixel(i * factor + dx, j * factor + dy)[c];
        }
        out.rgba[4 * (std::size_t(j) * std::size_t(out.width) + std::size_t(i)) + std::size_t(c)] =
            std::uint8_t((sum + factor * factor / 2) / (factor * factor));
      }
    }
  }
  return out;
}

ImageDifference Compare(const Frame& a_full, const Frame& b_full, int factor) {
  if (a_full.width != b_full.width || a_full.height != b_full.height) {
    throw std::invalid_argument("Compare: images differ in size");
  }
  const Frame a = Downsample(a_full, factor);
  const Frame b = Downsample(b_full, factor);
  ImageDifference d;
  std::vector<int> per_pixel;
  double total = 0;
  for (int j = 0; j < a.height; ++j) {
    for (int i = 0; i < a.width; ++i) {
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        const int diff = std::abs(int(a.Pixel(i, j)[c]) - int(b.Pixel(i, j)[c]));
        total += diff;
        worst = std::max(worst, diff);
      }
      per_pixel.push_back(worst);
    }
  }
  d.mean = total / (3.0 * double(per_pixel.size()));
  std::sort(per_pixel.begin(), per_pixel.end());
  d.max = per_pixel.back();
  d.p99 = per_pixel[std::min(per_pixel.size() - 1, std::size_t(0.99 * double(per_pixel.size())))];

  // SSIM (Wang et al. 2004) on luma, non-overlapping 8×8 windows, constants for 8-bit range.
  const std::vector<double> ya = Luma(a);
  const std::vector<double> yb = Luma(b);
  const double c1 = std::pow(0.01 * 255, 2);
  const double c2 = std::pow(0.03 * 255, 2);
  double ssim_sum = 0;
  int windows = 0;
  for (int j0 = 0; j0 + 8 <= a.height; j0 += 8) {
    for (int i0 = 0; i0 + 8 <= a.width; i0 += 8) {
      double ma = 0, mb = 0;
      for (int j = j0; j < j0 + 8; ++j) {
        for (int i = i0; i < i0 + 8; ++i) {
          ma += ya[std::size_t(j * a.width + i)];
          mb += yb[std::size_t(j * a.width + i)];
        }
      }
      ma /= 64;
      mb /= 64;
      double va = 0, vb = 0, cov = 0;
      for (int j = j0; j < j0 + 8; ++j) {
        for (int i = i0; i < i0 + 8; ++i) {
          const double da = ya[std::size_t(j * a.width + i)] - ma;
          const double db = yb[std::size_t(j * a.width + i)] - mb;
          va += da * da;
          vb += db * db;
          cov += da * db;
        }
      }
      va /= 63;
      vb /= 63;
      cov /= 63;
      ssim_sum +=
          ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  }
  d.ssim = windows > 0 ? ssim_sum / windows : 1.0;
  return d;
}

}  // namespace avalon::testing
