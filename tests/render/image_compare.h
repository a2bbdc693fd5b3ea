// Perceptual image comparison for the golden-image tests: both images are box-filtered down by an
// integer factor (which forgives sub-pixel rasterisation differences between Mesa versions), then
// compared by per-channel mean and 99th-percentile absolute difference and by SSIM on luma.
#pragma once

#include <string>

#include "render/frame.h"

namespace avalon::testing {

struct ImageDifference {
  double mean = 0;  ///< mean absolute difference over pixels and RGB channels [0, 255]
  double p99 = 0;   ///< 99th percentile of the per-pixel max-channel difference [0, 255]
  double max = 0;   ///< largest per-pixel max-channel difference [0, 255]: small objects moved
  double ssim = 1;  ///< mean structural similarity of luma in 8×8 windows, 1 for identical
  std::string Describe() const;
};

/// Box-filters an RGBA frame down by factor (width and height divided, remainder dropped).
Frame Downsample(const Frame& frame, int factor);
/// Compares two frames of equal size after downsampling both by factor.
ImageDifference Compare(const Frame& a, const Frame& b, int factor);

}  // namespace avalon::testing
