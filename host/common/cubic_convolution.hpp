// Keys cubic convolution (a = -0.5): the bicubic kernel used both when
// resampling forecasts onto tiles and by the host current model.
#pragma once

namespace glidepath {

// Weights of the four nodes around a fractional offset t in [0, 1).
inline void cubic_convolution_weights(double t, double w[4]) {
    const double a = -0.5;
    const auto near_weight = [a](double x) { return ((a + 2) * x - (a + 3)) * x * x + 1; };
    const auto far_weight = [a](double x) { return ((a * x - 5 * a) * x + 8 * a) * x - 4 * a; };
    w[0] = far_weight(1 + t);
    w[1] = near_weight(t);
    w[2] = near_weight(1 - t);
    w[3] = far_weight(2 - t);
}

}  // namespace glidepath
