#pragma once
// A GradientReducer for tests: what another rank's NaN looks like from here (the averaged gradients carry it).

#include <ATen/ATen.h>

#include <limits>
#include <vector>

#include "agents/gradient_reducer.h"

namespace ivrl::agents::testing {

class NanFromAnotherRank : public GradientReducer {
 public:
  void average_gradients(const std::vector<at::Tensor>& params) override {
    for (const at::Tensor& p : params) {
      if (p.grad().defined()) p.grad().fill_(std::numeric_limits<float>::quiet_NaN());
    }
  }
};

}  // namespace ivrl::agents::testing
