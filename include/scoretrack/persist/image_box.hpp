#pragma once
// An axis-aligned 2-D box in pixel coordinates: x1 <= x2, y1 <= y2 (x right, y down).
#include <optional>

namespace scoretrack::persist {

struct ImageBox {
  double x1 = 0.0;
  double y1 = 0.0;
  double x2 = 0.0;
  double y2 = 0.0;

  double width() const { return x2 - x1; }
  double height() const { return y2 - y1; }
  double area() const { return width() * height(); }
};

// Intersection over union; 0 when either box has no area.
double iou(const ImageBox& a, const ImageBox& b);

// The part of the box inside [0, width] x [0, height]; nullopt when nothing of positive area remains.
std::optional<ImageBox> clip_to_image(const ImageBox& box, double width, double height);

}  // namespace scoretrack::persist
