// KernelErrorAccumulator (kernel_error.hpp).
#include "eval/kernel_error.hpp"

#include <algorithm>
#include <cmath>

namespace hf::eval {

void KernelErrorAccumulator::add(double ref, double test) {
  const double abs_err = std::fabs(test - ref);
  max_abs_ = std::max(max_abs_, abs_err);
  ++elements_;
  if (ref != 0.0) {
    sum_rel_ += abs_err / std::fabs(ref);
    ++rel_count_;
  }
}

void KernelErrorAccumulator::add(const Vec3f& ref, const Vec3f& test) {
  const double dx = double(test.x) - ref.x, dy = double(test.y) - ref.y, dz = double(test.z) - ref.z;
  const double abs_err = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double norm = std::sqrt(double(ref.x) * ref.x + double(ref.y) * ref.y + double(ref.z) * ref.z);
  max_abs_ = std::max(max_abs_, abs_err);
  ++elements_;
  if (norm != 0.0) {
    sum_rel_ += abs_err / norm;
    ++rel_count_;
  }
}

void KernelErrorAccumulator::merge(const KernelErrorAccumulator& o) {
  sum_rel_ += o.sum_rel_;
  max_abs_ = std::max(max_abs_, o.max_abs_);
  rel_count_ += o.rel_count_;
  elements_ += o.elements_;
  mismatches_ += o.mismatches_;
}

void merge(KernelError& total, const KernelError& e) {
  const double n = double(total.elements) + double(e.elements);
  if (n > 0)
    total.mean_rel_error_pct = (total.mean_rel_error_pct * total.elements + e.mean_rel_error_pct * e.elements) / n;
  total.max_abs_error = std::max(total.max_abs_error, e.max_abs_error);
  total.validity_mismatches += e.validity_mismatches;
  total.elements += e.elements;
}

KernelError KernelErrorAccumulator::result() const {
  KernelError e;
  e.mean_rel_error_pct = rel_count_ ? 100.0 * sum_rel_ / double(rel_count_) : 0.0;
  e.max_abs_error = max_abs_;
  e.validity_mismatches = mismatches_;
  e.elements = elements_;
  return e;
}

}  // namespace hf::eval
