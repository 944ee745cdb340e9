#include "agents/gradient_reducer.h"

#include <torch/torch.h>

namespace ivrl::agents {

bool gradients_finite(const std::vector<at::Tensor>& params) {
  std::vector<at::Tensor> norms;
  for (const at::Tensor& p : params) {
    if (p.grad().defined()) norms.push_back(p.grad().detach().abs().sum().to(torch::kFloat64));
  }
  return norms.empty() || torch::stack(norms).sum().isfinite().item<bool>();
}

}  // namespace ivrl::agents
