// SPDX-License-Identifier: MIT
#include "hydro/forces/DecompositionTableCache.h"

#include "hydro/forces/DecompositionTransferTable.h"

#include <algorithm>

namespace hullwave {

std::shared_ptr<const DecompositionTransferTable>
DecompositionTableCache::table(const HeadTransverseDecomposition& model,
                               const std::shared_ptr<const WaveField>& waves, double speed,
                               const DecompositionTableSettings& settings) {
  // The seed variant is a zero-speed model: every speed gives its one table.
  if (model.settings().variant == DecompositionVariant::Seed) speed = 0.0;
  const std::lock_guard<std::mutex> lock(mutex_);
  std::erase_if(entries_, [](const Entry& e) { return e.table.expired() || e.waves.expired(); });
  for (const Entry& e : entries_)
    if (e.model == &model && e.waves.lock() == waves && e.speed == speed && e.accuracy == settings.accuracy &&
        e.speedHalfWidth == settings.speedHalfWidth)
      if (auto kept = e.table.lock()) return kept;
  auto made = std::make_shared<const DecompositionTransferTable>(model, *waves, speed, settings);
  entries_.push_back({&model, waves, speed, settings.accuracy, settings.speedHalfWidth, made});
  return made;
}

std::size_t DecompositionTableCache::liveTables() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return std::size_t(
      std::count_if(entries_.begin(), entries_.end(), [](const Entry& e) { return !e.table.expired(); }));
}

} // namespace hullwave
