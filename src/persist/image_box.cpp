#include "scoretrack/persist/image_box.hpp"

#include <algorithm>

namespace scoretrack::persist {

double iou(const ImageBox& a, const ImageBox& b) {
  const double area_a = a.area();
  const double area_b = b.area();
  if (!(area_a > 0.0) || !(area_b > 0.0)) return 0.0;
  const double w = std::min(a.x2, b.x2) - std::max(a.x1, b.x1);
  const double h = std::min(a.y2, b.y2) - std::max(a.y1, b.y1);
  if (w <= 0.0 || h <= 0.0) return 0.0;
  const double inter = w * h;
  return inter / (area_a + area_b - inter);
}

std::optional<ImageBox> clip_to_image(const ImageBox& box, double width, double height) {
  const ImageBox c{std::max(box.x1, 0.0), std::max(box.y1, 0.0), std::min(box.x2, width),
                   std::min(box.y2, height)};
  if (!(c.x2 > c.x1) || !(c.y2 > c.y1)) return std::nullopt;
  return c;
}

}  // namespace scoretrack::persist
