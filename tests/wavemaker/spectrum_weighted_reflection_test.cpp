// The spectrum-weighted bulk reflection K_r = sqrt(int |R|^2 S df / int S df) of a JONSWAP sea
// (wavemaker/wave_spectrum.hpp), against exact values: a constant |R| = c gives c; an |R| that is 1
// below f_p and 0 above gives the square root of the fraction of m0 below f_p, computed here with
// an independent composite Simpson rule on 20,000 panels (the two rules agree to 1e-6 relative; the
// tolerance 1e-5 leaves room for the midpoint rule's O(df^2)).
#include "wavemaker/wave_spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace coflume::wavemaker {
namespace {

double simpson(double a, double b, int panels, double tp, double gamma) {
  const double h = (b - a) / panels;
  double sum = jonswap_shape(a, tp, gamma) + jonswap_shape(b, tp, gamma);
  for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4.0 : 2.0) * jonswap_shape(a + i * h, tp, gamma);
  return sum * h / 3.0;
}

TEST(SpectrumWeightedReflection, ConstantReflectionIsItsOwnBulkValue) {
  for (double gamma : {1.0, 3.3, 7.0})
    EXPECT_NEAR(spectrum_weighted_reflection([](double) { return 0.37; }, 1.3, gamma), 0.37, 1e-14) << gamma;
}

TEST(SpectrumWeightedReflection, AStepAtThePeakGivesTheShareOfTheSpectrumBelowIt) {
  const double tp = 1.3, fp = 1.0 / tp;
  for (double gamma : {1.0, 3.3}) {
    const double below = simpson(0.5 * fp, fp, 20000, tp, gamma), all = below + simpson(fp, 3.0 * fp, 20000, tp, gamma);
    const double kr = spectrum_weighted_reflection([&](double f) { return f < fp ? 1.0 : 0.0; }, tp, gamma);
    EXPECT_NEAR(kr, std::sqrt(below / all), 1e-5) << gamma;
    // A peakier sea puts more of its energy near f_p, but the share below the peak stays under a half
    // (the spectrum's tail lies above f_p).
    EXPECT_LT(kr, std::sqrt(0.5));
  }
}

TEST(SpectrumWeightedReflection, RefusesAMeaninglessSea) {
  const auto one = [](double) { return 1.0; };
  EXPECT_THROW(spectrum_weighted_reflection(one, 0.0, 3.3), std::invalid_argument);
  EXPECT_THROW(spectrum_weighted_reflection(one, 1.3, 0.5), std::invalid_argument);
  EXPECT_THROW(spectrum_weighted_reflection(one, 1.3, 3.3, SpectralBand{2.0, 1.0, 100}), std::invalid_argument);
}

}  // namespace
}  // namespace coflume::wavemaker
