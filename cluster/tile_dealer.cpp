#include "cluster/tile_dealer.hpp"

#include <algorithm>

namespace hillray::cluster {

TileDealer::TileDealer(std::vector<int> tiles, int ranks)
    : tiles_(std::move(tiles)), held_(static_cast<std::size_t>(ranks)), finishedBy_(static_cast<std::size_t>(ranks)) {}

std::vector<int> TileDealer::deal(int rank, int count) {
  const std::lock_guard lock(mutex_);
  std::vector<int> dealt;
  while (!stopped_ && next_ < tiles_.size() && static_cast<int>(dealt.size()) < count) dealt.push_back(tiles_[next_++]);
  auto& held = held_.at(static_cast<std::size_t>(rank));
  held.insert(held.end(), dealt.begin(), dealt.end());
  return dealt;
}

bool TileDealer::finished(int rank, int tile) {
  const std::lock_guard lock(mutex_);
  auto& held = held_.at(static_cast<std::size_t>(rank));
  const auto found = std::find(held.begin(), held.end(), tile);
  if (found == held.end()) return false;
  held.erase(found);
  ++finishedBy_[static_cast<std::size_t>(rank)];
  ++finished_;
  return true;
}

void TileDealer::stopDealing() {
  const std::lock_guard lock(mutex_);
  stopped_ = true;
}

int TileDealer::total() const { return static_cast<int>(tiles_.size()); }

int TileDealer::finishedCount() const {
  const std::lock_guard lock(mutex_);
  return finished_;
}

bool TileDealer::allFinished() const { return finishedCount() == total(); }

std::vector<int> TileDealer::held(int rank) const {
  const std::lock_guard lock(mutex_);
  return held_.at(static_cast<std::size_t>(rank));
}

int TileDealer::finishedBy(int rank) const {
  const std::lock_guard lock(mutex_);
  return finishedBy_.at(static_cast<std::size_t>(rank));
}

}  // namespace hillray::cluster
