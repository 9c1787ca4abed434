#include "algo/lens/lens_model.hpp"

#include <cmath>

namespace stridecam {

void distort_pixel(const CameraCalibration& c, double x_px, double y_px, double* dx_px,
                   double* dy_px) {
  const double x = (x_px - c.cx) / c.fx, y = (y_px - c.cy) / c.fy;
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (c.k1 + r2 * (c.k2 + r2 * c.k3));
  const double xd = x * radial + 2 * c.p1 * x * y + c.p2 * (r2 + 2 * x * x);
  const double yd = y * radial + c.p1 * (r2 + 2 * y * y) + 2 * c.p2 * x * y;
  *dx_px = xd * c.fx + c.cx;
  *dy_px = yd * c.fy + c.cy;
}

void undistort_pixel(const CameraCalibration& c, double x_px, double y_px, double* ux_px,
                     double* uy_px) {
  const double xd = (x_px - c.cx) / c.fx, yd = (y_px - c.cy) / c.fy;
  double x = xd, y = yd;
  for (int i = 0; i < 20; ++i) {  // fixed point, as OpenCV's undistortPoints
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (c.k1 + r2 * (c.k2 + r2 * c.k3));
    const double dx = 2 * c.p1 * x * y + c.p2 * (r2 + 2 * x * x);
    const double dy = c.p1 * (r2 + 2 * y * y) + 2 * c.p2 * x * y;
    x = (xd - dx) / radial;
    y = (yd - dy) / radial;
  }
  *ux_px = x * c.fx + c.cx;
  *uy_px = y * c.fy + c.cy;
}

}  // namespace stridecam
