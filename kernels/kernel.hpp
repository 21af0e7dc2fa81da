#pragma once
// The dimensioned smoothing kernel used in the particle loops.
//   W(r, h)      = sigma_d / h^d * f_d(q),          q = r/h
//   dW/dr        = sigma_d / h^(d+1) * f_d'(q)
//   d2W/dr2      = sigma_d / h^(d+2) * f_d''(q)
//   grad_i W     = dW/dr * (x_i - x_j) / r          (0 at r = 0)
// with f_d = dimension_form_t<Shape, d> (the shape's own f except for shapes whose form depends
// on the dimension, see kernels/dimension_form.hpp) and sigma_d = Shape::sigma(d).
// Units: r, h in m; W in m^-d, dW/dr in m^-(d+1), d2W/dr2 in m^-(d+2).
#include "core/types.hpp"
#include "kernels/dimension_form.hpp"

namespace msph::kernels {

// x^N for a compile-time N >= 1 (no pow() in the particle loops).
template <int N>
constexpr double ipow(double x) {
  double p = x;
  for (int i = 1; i < N; ++i) p *= x;
  return p;
}

template <class Shape, int Dim>
struct Kernel {
  static_assert(Dim >= 1 && Dim <= 3, "kernels are defined in 1, 2 and 3 dimensions");
  using shape = Shape;
  using form = dimension_form_t<Shape, Dim>;
  static constexpr double support = Shape::support;  // in units of h

  // Normalisation sigma_d (dimensionless), evaluated once.
  static double sigma() {
    static const double s = Shape::sigma(Dim);
    return s;
  }
  // Support radius in m.
  static double radius(double h) { return support * h; }

  static double W(double r, double h) {
    const double ih = 1.0 / h;
    return sigma() * ipow<Dim>(ih) * form::f(r * ih);
  }
  static double dWdr(double r, double h) {
    const double ih = 1.0 / h;
    return sigma() * ipow<Dim + 1>(ih) * form::df(r * ih);
  }
  static double d2Wdr2(double r, double h) {
    const double ih = 1.0 / h;
    return sigma() * ipow<Dim + 2>(ih) * form::d2f(r * ih);
  }
  // W, dW/dr and d2W/dr2 at one r (the MSPH test functions need all three): one 1/h and one
  // chain of its powers for the three (so the last bits may differ from the separate functions).
  static void radial(double r, double h, double& w, double& dw, double& d2w) {
    const double ih = 1.0 / h;
    const double q = r * ih;
    const double s0 = sigma() * ipow<Dim>(ih), s1 = s0 * ih, s2 = s1 * ih;
    w = s0 * form::f(q);
    dw = s1 * form::df(q);
    d2w = s2 * form::d2f(q);
  }
  // Gradient with respect to x_i of W(|x_i - x_j|, h); dx = x_i - x_j, r = |dx|.
  static Vec<Dim> gradW(const Vec<Dim>& dx, double r, double h) {
    if (!(r > 0.0)) return Vec<Dim>::Zero();
    return gradient(dx, r, dWdr(r, h));
  }
  // The same from dW/dr already taken at r (0 at r = 0).
  static Vec<Dim> gradient(const Vec<Dim>& dx, double r, double dwdr) {
    if (!(r > 0.0)) return Vec<Dim>::Zero();
    return (dwdr / r) * dx;
  }
};

}  // namespace msph::kernels
