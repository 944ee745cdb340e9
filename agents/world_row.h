#pragma once
// The progress row of a data-parallel world: each rank's row turned into sums the ranks can add up with one
// all-reduce, and the all-ranks row made from those sums (agents/trainer.cpp writes it to progress.csv).

#include <cstddef>
#include <vector>

#include "agents/training_log.h"

namespace ivrl::agents {

/// `row` as sums over ranks: steps, frames, episodes and the rate as they are; each episode mean
/// multiplied by whether this rank has ended an episode (and that flag); metrics and needs as they are.
std::vector<double> row_sums(const ProgressRow& row);

/// The all-ranks row from the element-wise sum of `world_size` ranks' row_sums (each with `metrics` metrics
/// and `needs` needs weights): steps, frames, episodes and the rate summed; the episode means averaged over
/// the ranks that have ended an episode (0 while none has); metrics and needs averaged over all ranks.
ProgressRow world_row(const std::vector<double>& sums, int world_size, std::size_t metrics, std::size_t needs);

}  // namespace ivrl::agents
