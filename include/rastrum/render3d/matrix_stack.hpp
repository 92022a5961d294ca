// OpenGL's matrix stack: a bounded stack whose top is the current matrix. Push copies the
// top, mult post-multiplies it (top = top * M, as glMultMatrix). Overflow and underflow are
// errors that leave the stack unchanged.
#pragma once

#include <cstddef>
#include <vector>

#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::render3d {

class MatrixStack {
 public:
  // The minimum depths GL requires.
  static constexpr std::size_t kModelviewDepth = 32;
  static constexpr std::size_t kProjectionDepth = 2;

  // A stack holding at most max(max_depth, 1) matrices, starting with the identity.
  explicit MatrixStack(std::size_t max_depth);

  Status push();
  Status pop();
  void load(const Mat4& m);
  void load_identity();
  void mult(const Mat4& m);
  const Mat4& top() const { return entries_.back(); }
  std::size_t depth() const { return entries_.size(); }
  std::size_t max_depth() const { return max_depth_; }

 private:
  std::size_t max_depth_;
  std::vector<Mat4> entries_;
};

}  // namespace rastrum::render3d
