#pragma once
// Rank 0's book of a distributed render: the tiles not yet handed out, in order, dealt a few
// at a time to whichever rank asks (so a fast rank simply asks more often and a slow one
// never holds up more than its last few tiles), and which rank holds which tile until it
// comes back. Safe to call from several threads (rank 0's own render thread deals to itself).

#include <mutex>
#include <vector>

namespace hillray::cluster {

class TileDealer {
 public:
  // `tiles`: the tiles to render, in the order to hand them out; `ranks`: how many ask.
  TileDealer(std::vector<int> tiles, int ranks);

  // Up to `count` tiles for `rank`, now held by it; none once every tile is dealt or after
  // stopDealing().
  std::vector<int> deal(int rank, int count);
  // `rank` has finished `tile`. Returns false (and changes nothing) if it did not hold it.
  bool finished(int rank, int tile);
  // No more tiles are dealt.
  void stopDealing();

  int total() const;
  int finishedCount() const;
  bool allFinished() const;
  // The tiles `rank` holds (dealt, not yet back), in the order dealt.
  std::vector<int> held(int rank) const;
  int finishedBy(int rank) const;

 private:
  mutable std::mutex mutex_;
  std::vector<int> tiles_;
  std::size_t next_ = 0;
  bool stopped_ = false;
  std::vector<std::vector<int>> held_;
  std::vector<int> finishedBy_;
  int finished_ = 0;
};

}  // namespace hillray::cluster
