#include "render/instruments.h"

#include <algorithm>

namespace avalon {

void StripChart::Push(float value) {
  values_[next_] = value;
  next_ = (next_ + 1) % kCapacity;
  size_ = std::min(size_ + 1, kCapacity);
}

void StripChart::Clear() {
  next_ = 0;
  size_ = 0;
}

float StripChart::Min() const {
  if (size_ == 0) return 0;
  float lo = (*this)[0];
  for (std::size_t i = 1; i < size_; ++i) lo = std::min(lo, (*this)[i]);
  return lo;
}

float StripChart::Max() const {
  if (size_ == 0) return 0;
  float hi = (*this)[0];
  for (std::size_t i = 1; i < size_; ++i) hi = std::max(hi, (*this)[i]);
  return hi;
}

}  // namespace avalon
