// Materials: how a texture samples coordinates outside [0, 1].
#include <algorithm>
#include <cmath>

#include "crackkit/mesh.hpp"

namespace crackkit {

Vec2 wrap_uv(Vec2 uv, UvWrap wrap_u, UvWrap wrap_v) {
  auto fold = [](double x, UvWrap w) {
    if (!std::isfinite(x)) return x;
    switch (w) {
      case UvWrap::ClampToEdge:
        return std::clamp(x, 0.0, 1.0);
      case UvWrap::MirroredRepeat: {
        const double f = x - 2 * std::floor(x / 2);  // [0, 2)
        return f <= 1 ? f : 2 - f;
      }
      case UvWrap::Repeat:
        break;
    }
    return x - std::floor(x);  // [0, 1)
  };
  return {fold(uv.x, wrap_u), fold(uv.y, wrap_v)};
}

}  // namespace crackkit
