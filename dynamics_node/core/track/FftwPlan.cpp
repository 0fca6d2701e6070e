#include "dynamics_node/core/track/FftwPlan.hpp"

#include <new>
#include <stdexcept>

namespace railcosim::dynamics::track {

FftwPlan::FftwPlan(std::size_t n, Direction dir) : n_(n) {
  if (n < 2) throw std::invalid_argument("FFT size must be >= 2");
  real_ = static_cast<double*>(fftw_malloc(sizeof(double) * n));
  spec_ = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (n / 2 + 1)));
  if (!real_ || !spec_) {
    fftw_free(real_);
    fftw_free(spec_);
    throw std::bad_alloc();
  }
  const int ni = static_cast<int>(n);
  plan_ = dir == Direction::RealToComplex ? fftw_plan_dft_r2c_1d(ni, real_, spec_, FFTW_ESTIMATE)
                                          : fftw_plan_dft_c2r_1d(ni, spec_, real_, FFTW_ESTIMATE);
  if (!plan_) {
    fftw_free(real_);
    fftw_free(spec_);
    throw std::runtime_error("FFTW could not create a plan");
  }
}

FftwPlan::~FftwPlan() {
  fftw_destroy_plan(plan_);
  fftw_free(real_);
  fftw_free(spec_);
}

}  // namespace railcosim::dynamics::track
