#include "rastrum/render3d/matrix_stack.hpp"

#include <algorithm>

namespace rastrum::render3d {

MatrixStack::MatrixStack(std::size_t max_depth) : max_depth_(std::max<std::size_t>(max_depth, 1)) {
  entries_.reserve(max_depth_);
  entries_.push_back(Mat4::identity());
}

Status MatrixStack::push() {
  if (entries_.size() >= max_depth_) return make_error("matrix stack overflow");
  entries_.push_back(entries_.back());
  return {};
}

Status MatrixStack::pop() {
  if (entries_.size() <= 1) return make_error("matrix stack underflow");
  entries_.pop_back();
  return {};
}

void MatrixStack::load(const Mat4& m) {
  entries_.back() = m;
}

void MatrixStack::load_identity() {
  entries_.back() = Mat4::identity();
}

void MatrixStack::mult(const Mat4& m) {
  entries_.back() = entries_.back() * m;
}

}  // namespace rastrum::render3d
