#include "cli/distributed_render.hpp"

#include "cli/exit_status.hpp"
#include "cli/render_display.hpp"
#include "cli/rank_scene.hpp"
#include "cli/render_job.hpp"
#include "cli/scene_loading.hpp"
#include "cluster/mpi_launch.hpp"
#include "cluster/mpi_world.hpp"
#include "cluster/scene_bundle.hpp"
#include "cluster/tile_dealer.hpp"
#include "cluster/tile_messages.hpp"
#include "image/image_io.hpp"
#include "interpreter/file_search.hpp"
#include "platform/interrupt.hpp"
#include "platform/temporary_directory.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <cstdlib>
#include <deque>
#include <exception>
#include <functional>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace hillray::cli {

namespace fs = std::filesystem;
using cluster::Message;
using cluster::MpiWorld;
using cluster::Tag;
using Clock = std::chrono::steady_clock;

namespace {

// Hidden hooks for the tests (docs/cluster.md does not list them):
//   HILLRAY_TEST_RANK_DIES=R:K   rank R (not 0) kills itself (SIGKILL) after sending K tiles
//   HILLRAY_TEST_TILE_FAILS=T    rendering tile T fails, on whichever rank has it
//   HILLRAY_TEST_TILE_FAILS=T@C  the same, only in the frame whose clock is C (--frames)
struct TestHooks {
  int dyingRank = -1;
  int dyingAfterTiles = 0;
  int failingTile = -1;
  std::optional<double> failingClock;
};

TestHooks testHooks() {
  TestHooks hooks;
  if (const char* text = std::getenv("HILLRAY_TEST_RANK_DIES")) {
    std::istringstream in(text);
    char colon = 0;
    if (!(in >> hooks.dyingRank >> colon >> hooks.dyingAfterTiles) || colon != ':') hooks.dyingRank = -1;
  }
  if (const char* text = std::getenv("HILLRAY_TEST_TILE_FAILS")) {
    hooks.failingTile = std::atoi(text);
    if (const char* at = std::strchr(text, '@')) hooks.failingClock = std::atof(at + 1);
  }
  return hooks;
}

// The clock among the names bound before the scene ran (0 when none is).
double clockOf(const NamedValues& names) {
  for (const auto& [name, value] : names) {
    if (name == "clock") return value;
  }
  return 0.0;
}

void failIfHooked(const TestHooks& hooks, int tile, double clock) {
  if (tile == hooks.failingTile && (!hooks.failingClock || *hooks.failingClock == clock)) {
    throw TileFailure(tile, "the test hook HILLRAY_TEST_TILE_FAILS failed it");
  }
}

int threadsOf(const RenderSettings& settings) {
  if (settings.threads > 0) return settings.threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string tileText(int index, const std::vector<Tile>& tiles) {
  std::string text = "tile " + std::to_string(index);
  if (index >= 0 && static_cast<size_t>(index) < tiles.size()) {
    const Tile& t = tiles[static_cast<size_t>(index)];
    text += " (pixels " + std::to_string(t.x0) + ".." + std::to_string(t.x1 - 1) + " x " + std::to_string(t.y0) +
            ".." + std::to_string(t.y1 - 1) + ")";
  }
  return text;
}

std::string tileListText(const std::vector<int>& indices) {
  std::string text = indices.size() == 1 ? "tile " : "tiles ";
  for (size_t i = 0; i < indices.size(); ++i) text += (i ? ", " : "") + std::to_string(indices[i]);
  return text;
}

// ---- the other ranks ----------------------------------------------------------------

class Worker {
 public:
  Worker(MpiWorld& world, const RenderOptions& options) : world_(world), options_(options), hooks_(testHooks()) {}

  // Renders the tiles rank 0 deals for the scene in `bundleBytes`; true when the image was
  // finished (this rank's statistics sent: the job may go on to another frame), false when the
  // job is ending (a failure, a stop, a signal).
  bool run(std::string bundleBytes) {
    const platform::InterruptScope interrupt;
    interrupt_ = &interrupt;
    std::optional<MirroredScene> mirror;
    LoadedScene loaded;
    std::unique_ptr<TileRenderer> renderer;
    try {
      mirror.emplace(bundleBytes, world_.rank(), options_.input.readAccess);
      bundleBytes.clear();
      loaded = mirror->load();
      clock_ = clockOf(mirror->names());
      renderer = std::make_unique<TileRenderer>(loaded.evaluation.scene, renderSettingsFor(options_));
    } catch (const std::exception& error) {
      failed({-1, error.what()});
      return false;
    }
    const int count = threadsOf(renderSettingsFor(options_));
    Image image = renderer->blankImage();
    cluster::RankStatistics statistics;
    world_.send(0, int(Tag::workRequest), cluster::encodeCount(count));
    for (;;) {
      const auto asked = Clock::now();
      const std::optional<Message> message = waitFor({Tag::work, Tag::stop});
      statistics.waitingSeconds += secondsSince(asked);
      if (!message) {
        world_.abandon();
        return false;
      }
      if (message->tag == int(Tag::stop)) {
        acknowledgeStop();
        return false;
      }
      const std::vector<int> tiles = cluster::decodeTileList(message->bytes);
      if (tiles.empty()) break;
      // Ask ahead: the next tiles arrive while these are rendered.
      world_.send(0, int(Tag::workRequest), cluster::encodeCount(count));
      bool stop = false;
      TileSetControl control;
      control.onTileDone = [&](int index) {
        failIfHooked(hooks_, index, clock_);
        const auto sending = Clock::now();
        world_.send(0, int(Tag::tileDone),
                    cluster::encodeTileDone(index, renderer->tiles()[static_cast<size_t>(index)], image,
                                            renderer->raysTraced()));
        statistics.sendingSeconds += secondsSince(sending);
        ++statistics.tiles;
        if (world_.rank() == hooks_.dyingRank && statistics.tiles == hooks_.dyingAfterTiles) std::raise(SIGKILL);
      };
      control.shouldStop = [&] {
        collect();
        stop = stop || stopPending() || interrupted();
        return stop;
      };
      try {
        renderer->renderTiles(tiles, image, control);
      } catch (const TileFailure& failure) {
        failed({failure.tile(), failure.what()});
        return false;
      } catch (const std::exception& error) {
        failed({-1, error.what()});
        return false;
      }
      if (stop) {
        waitForStop();
        return false;
      }
    }
    const RenderStatistics rendered = renderer->statistics();
    statistics.counters = rendered.counters;
    statistics.seconds = rendered.seconds;
    world_.send(0, int(Tag::statistics), cluster::encodeRankStatistics(statistics));
    return true;
  }

 private:
  // Receives what has arrived into the queue.
  void collect() {
    while (std::optional<Message> message = world_.tryReceive()) pending_.push_back(std::move(*message));
  }

  bool stopPending() const {
    return std::any_of(pending_.begin(), pending_.end(), [](const Message& m) { return m.tag == int(Tag::stop); });
  }

  // A signal says stop: rank 0 hears of it once, and decides.
  bool interrupted() {
    if (!interrupt_->requested()) return false;
    if (!toldStopping_) {
      toldStopping_ = true;
      world_.send(0, int(Tag::stopping), {});
    }
    return true;
  }

  // The first queued or arriving message with one of `tags` (a stop comes first); none if the
  // wait ends without one (this rank was interrupted and rank 0 does not answer).
  std::optional<Message> waitFor(std::initializer_list<Tag> tags) {
    for (;;) {
      collect();
      for (auto it = pending_.begin(); it != pending_.end(); ++it) {
        if (it->tag == int(Tag::stop)) return take(it);
      }
      for (auto it = pending_.begin(); it != pending_.end(); ++it) {
        if (std::find(tags.begin(), tags.end(), Tag(it->tag)) != tags.end()) return take(it);
      }
      if (interrupted() && Clock::now() - firstInterrupt() > std::chrono::seconds(2)) return std::nullopt;
      if (std::optional<Message> message = world_.receive(std::chrono::milliseconds(50))) {
        pending_.push_back(std::move(*message));
      }
    }
  }

  Clock::time_point firstInterrupt() {
    if (!interruptSeen_) interruptSeen_ = Clock::now();
    return *interruptSeen_;
  }

  Message take(std::deque<Message>::iterator it) {
    Message message = std::move(*it);
    pending_.erase(it);
    return message;
  }

  void failed(const cluster::Failure& failure) {
    world_.send(0, int(Tag::failed), cluster::encodeFailure(failure));
    waitForStop();
  }

  void waitForStop() {
    if (waitFor({Tag::stop})) {
      acknowledgeStop();
    } else {
      world_.abandon();
    }
  }

  void acknowledgeStop() {
    world_.send(0, int(Tag::stopped), {});
    if (toldStopping_) world_.abandon();  // a signal: the launcher is ending the job (mpi_world.hpp)
  }

  MpiWorld& world_;
  const RenderOptions& options_;
  const TestHooks hooks_;
  const platform::InterruptScope* interrupt_ = nullptr;
  double clock_ = 0.0;  // the frame's (test hooks)
  std::deque<Message> pending_;
  bool toldStopping_ = false;
  std::optional<Clock::time_point> interruptSeen_;
};

// ---- rank 0 -------------------------------------------------------------------------

// Why a distributed render ended before its last tile.
struct Ending {
  enum class Kind { finished, failed, signalled, protocol } kind = Kind::finished;
  int rank = 0;                   // failed: the rank that failed
  cluster::Failure failure;       // failed: its tile (-1: none) and what
  std::vector<int> signalledRanks;  // signalled: the ranks a signal reached (rank 0 first if it)
  std::string protocolError;

  static Ending failed(int rank, cluster::Failure failure) {
    Ending ending;
    ending.kind = Kind::failed;
    ending.rank = rank;
    ending.failure = std::move(failure);
    return ending;
  }
  static Ending protocol(std::string what) {
    Ending ending;
    ending.kind = Kind::protocol;
    ending.protocolError = std::move(what);
    return ending;
  }
};

class Coordinator {
 public:
  Coordinator(MpiWorld& world, const RenderOptions& options, const Evaluation& evaluation, const NamedValues& names)
      : world_(world),
        options_(options),
        hooks_(testHooks()),
        clock_(clockOf(names)),
        region_(renderRegion(options)),
        renderer_(evaluation.scene, renderSettingsFor(options)),
        wanted_(tilesMeeting(renderer_.tiles(), region_)),
        state_(startingState(evaluation, names, options, region_, renderer_, static_cast<int>(wanted_.size()))),
        dealer_(tilesLeft(wanted_, state_.tiles), world.size()),
        rays_(static_cast<size_t>(world.size())),
        rankStatistics_(static_cast<size_t>(world.size())),
        stoppingSeen_(static_cast<size_t>(world.size())) {}

  int run() {
    const platform::InterruptScope interrupt;
    DisplayOptions displayOptions;
    displayOptions.protocol = previewProtocol(options_.preview);
    displayOptions.live = options_.preview.live;
    doneAtStart_ = static_cast<int>(state_.tiles.size());
    displayOptions.doneAtStart = doneAtStart_;
    displayOptions.quiet = options_.input.messages.quiet;
    RenderDisplay display("rendering on " + std::to_string(world_.size()) + " ranks", displayOptions);
    display_ = &display;
    const auto start = Clock::now();
    display.begin(state_.image);
    std::jthread local([this] { renderLocally(); });

    Ending ending;
    while (ending.kind == Ending::Kind::finished) {
      bool idle = true;
      try {
        while (std::optional<Message> message = world_.tryReceive()) {
          idle = false;
          handle(*message, ending);
          if (ending.kind != Ending::Kind::finished) break;
        }
      } catch (const std::exception& error) {
        ending = Ending::protocol(error.what());
      }
      if (ending.kind != Ending::Kind::finished) break;
      idle = takeLocalTiles(ending) && idle;
      if (ending.kind != Ending::Kind::finished) break;
      if (interrupt.requested()) {
        ending.kind = Ending::Kind::signalled;
        ending.signalledRanks.push_back(0);
        break;
      }
      if (dealer_.allFinished() && statisticsReceived_ == world_.size() - 1 && localDone_.load()) break;
      if (idle) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    const double seconds = secondsSince(start);

    if (ending.kind != Ending::Kind::finished) {
      display.stopping();
      dealer_.stopDealing();
      stopLocal_ = true;
      takeLocalTiles(ending);
      // First the state and the message: when the launcher is killing the job, time is short.
      keepFinishedTiles();
      display.finish(nullptr);
      reportEnding(ending);
      display.restore();
      if (ending.kind == Ending::Kind::signalled) {
        // The launcher is ending the job: the ranks alive say so, a dead one never answers.
        listenForStoppingRanks(ending);
        reportSilentRanks();
        for (int rank = 1; rank < world_.size(); ++rank) {
          if (stoppingSeen_[static_cast<size_t>(rank)]) sendStop(rank);
        }
        world_.abandon();
        return interruptedExitStatus;
      }
      for (int rank = 1; rank < world_.size(); ++rank) sendStop(rank);
      drainUntilStopped(std::chrono::seconds(10));
      return 1;
    }

    local.join();
    const Image image = outputImage(state_.image, region_, options_.crop);
    display.finish(&image);
    if (options_.statistics) printStatistics(seconds);
    writeImage(options_.output, image, ImageWriteOptions{options_.bitDepth, options_.alpha});
    std::error_code ignored;
    fs::remove(stateFileFor(options_.output), ignored);
    if (!options_.input.messages.quiet) {
      std::cerr << "hillray: wrote " << options_.output.string() << " (" << image.width << "x" << image.height
                << ", " << seconds << " s, " << world_.size() << " ranks)\n";
    }
    display.restore();
    return 0;
  }

 private:
  // Rank 0's own share: tiles dealt to itself, rendered on its threads.
  void renderLocally() {
    const int count = threadsOf(renderSettingsFor(options_));
    try {
      for (;;) {
        if (stopLocal_.load()) break;
        const std::vector<int> tiles = dealer_.deal(0, count);
        if (tiles.empty()) break;
        TileSetControl control;
        control.onTileDone = [&](int index) {
          failIfHooked(hooks_, index, clock_);
          const std::lock_guard lock(localMutex_);
          localFinished_.push_back(index);
        };
        control.shouldStop = [&] { return stopLocal_.load(); };
        renderer_.renderTiles(tiles, state_.image, control);
      }
    } catch (const TileFailure& failure) {
      const std::lock_guard lock(localMutex_);
      localFailure_ = cluster::Failure{failure.tile(), failure.what()};
    } catch (const std::exception& error) {
      const std::lock_guard lock(localMutex_);
      localFailure_ = cluster::Failure{-1, error.what()};
    }
    localDone_ = true;
  }

  // Takes rank 0's finished tiles; true if there were none.
  bool takeLocalTiles(Ending& ending) {
    std::vector<int> finished;
    std::optional<cluster::Failure> failure;
    {
      const std::lock_guard lock(localMutex_);
      finished.swap(localFinished_);
      failure = localFailure_;
    }
    rays_[0] = renderer_.raysTraced();
    for (const int index : finished) {
      dealer_.finished(0, index);
      tileArrived(index);
    }
    if (failure && ending.kind == Ending::Kind::finished) ending = Ending::failed(0, *failure);
    return finished.empty();
  }

  void tileArrived(int index) {
    state_.tiles.push_back(index);
    std::uint64_t rays = 0;
    for (const std::uint64_t n : rays_) rays += n;
    display_->tileDone(state_.image, renderer_.tiles()[static_cast<size_t>(index)],
                       static_cast<int>(state_.tiles.size()), static_cast<int>(wanted_.size()), rays);
  }

  void handle(const Message& message, Ending& ending) {
    const int rank = message.source;
    switch (Tag(message.tag)) {
      case Tag::workRequest:
        world_.send(rank, int(Tag::work), cluster::encodeTileList(dealer_.deal(rank, cluster::decodeCount(message.bytes))));
        return;
      case Tag::tileDone: {
        const cluster::TileDoneHeader header = cluster::decodeTileDoneHeader(message.bytes);
        if (!dealer_.finished(rank, header.index)) {
          throw std::runtime_error("rank " + std::to_string(rank) + " sent tile " + std::to_string(header.index) +
                                   ", which it was not given");
        }
        cluster::applyTileDone(message.bytes, renderer_.tiles(), state_.image);
        rays_[static_cast<size_t>(rank)] = header.raysSoFar;
        tileArrived(header.index);
        return;
      }
      case Tag::failed:
        ending = Ending::failed(rank, cluster::decodeFailure(message.bytes));
        return;
      case Tag::stopping:
        stoppingSeen_[static_cast<size_t>(rank)] = true;
        ending.kind = Ending::Kind::signalled;
        ending.signalledRanks.push_back(rank);
        return;
      case Tag::statistics:
        rankStatistics_[static_cast<size_t>(rank)] = cluster::decodeRankStatistics(message.bytes);
        ++statisticsReceived_;
        return;
      case Tag::work:
      case Tag::stop:
      case Tag::stopped:
      case Tag::trialDone:
        break;
    }
    throw std::runtime_error("rank " + std::to_string(rank) + " sent a message rank 0 does not take (tag " +
                             std::to_string(message.tag) + ")");
  }

  // The finished tiles go into the state file (no OUT is written for an unfinished job).
  void keepFinishedTiles() {
    if (state_.tiles.empty()) return;
    writeRenderState(stateFileFor(options_.output), state_);
  }

  // After a signal: the ranks that are alive got one too (the launcher signals every rank)
  // and say so within a moment; a rank that holds tiles and says nothing has likely died.
  void listenForStoppingRanks(Ending& ending) {
    const auto until = Clock::now() + std::chrono::milliseconds(250);
    while (Clock::now() < until) {
      std::optional<Message> message;
      try {
        message = world_.receive(std::chrono::milliseconds(20));
      } catch (const std::exception&) {
        break;
      }
      if (message && message->tag == int(Tag::stopped)) ++stoppedAnswers_;
      if (message && message->tag == int(Tag::stopping) && !stoppingSeen_[static_cast<size_t>(message->source)]) {
        stoppingSeen_[static_cast<size_t>(message->source)] = true;
        ending.signalledRanks.push_back(message->source);
      }
    }
  }

  void sendStop(int rank) {
    try {
      world_.send(rank, int(Tag::stop), {});
    } catch (const std::exception&) {
      // a rank that is gone cannot be told
    }
  }

  // Receives (and drops) whatever the other ranks still send until each has answered the
  // stop, so that none is left in a send that nobody receives; a rank that has died never
  // answers, hence the limit (the launcher is ending the job then anyway).
  void drainUntilStopped(std::chrono::seconds limit) {
    const auto until = Clock::now() + limit;
    // A rank that had already finished (its statistics came) has nothing more to send.
    while (stoppedAnswers_ + statisticsReceived_ < world_.size() - 1 && Clock::now() < until) {
      std::optional<Message> message;
      try {
        message = world_.receive(std::chrono::milliseconds(50));
      } catch (const std::exception&) {
        return;
      }
      if (message && message->tag == int(Tag::stopped)) ++stoppedAnswers_;
      if (message && message->tag == int(Tag::statistics)) ++statisticsReceived_;
    }
  }

  void reportEnding(const Ending& ending) {
    const std::vector<Tile>& tiles = renderer_.tiles();
    std::ostringstream text;
    switch (ending.kind) {
      case Ending::Kind::failed:
        text << "hillray: error: rank " << ending.rank << " failed"
             << (ending.failure.tile >= 0 ? " on " + tileText(ending.failure.tile, tiles)
                                          : std::string(" before rendering a tile"))
             << ": " << ending.failure.what;
        if (!ending.failure.what.empty() && ending.failure.what.back() != '\n') text << "\n";
        break;
      case Ending::Kind::signalled: {
        const bool here = !ending.signalledRanks.empty() && ending.signalledRanks.front() == 0;
        text << "hillray: error: the render was stopped by a signal (Ctrl-C or SIGTERM) "
             << (here ? "to rank 0" : "to rank " + std::to_string(ending.signalledRanks.front()))
             << ", as a launcher does when a rank dies or the job is cancelled\n";
        break;
      }
      case Ending::Kind::protocol:
        text << "hillray: error: " << ending.protocolError << "\n";
        break;
      case Ending::Kind::finished:
        break;
    }
    const int total = static_cast<int>(wanted_.size());
    text << "hillray: " << options_.output.string() << " was not written";
    if (state_.tiles.empty()) {
      text << " (no tile was finished)\n";
    } else {
      text << "; " << state_.tiles.size() << " of " << total << " tiles are kept in "
           << stateFileFor(options_.output).string() << ": the same command with --continue renders the rest\n";
    }
    std::cerr << text.str();
  }

  // The ranks that hold tiles and did not say a signal reached them.
  void reportSilentRanks() {
    std::ostringstream text;
    for (int rank = 1; rank < world_.size(); ++rank) {
      const std::vector<int> held = dealer_.held(rank);
      if (!stoppingSeen_[static_cast<size_t>(rank)] && !held.empty()) {
        text << "hillray: rank " << rank << " did not answer (it may have died) while it held " << tileListText(held)
             << "\n";
      }
    }
    std::cerr << text.str();
  }

  void printStatistics(double seconds) {
    RenderStatistics merged = renderer_.statistics();
    double rendering = merged.seconds;
    for (int rank = 1; rank < world_.size(); ++rank) {
      merged.counters.merge(rankStatistics_[static_cast<size_t>(rank)].counters);
      rendering += rankStatistics_[static_cast<size_t>(rank)].seconds;
    }
    merged.seconds = seconds;
    std::ostringstream text;
    text << formatStatistics(merged);
    text << "Ranks:             " << world_.size() << " (renderer time over all ranks " << rendering << " s)\n";
    for (int rank = 0; rank < world_.size(); ++rank) {
      const cluster::RankStatistics& r = rankStatistics_[static_cast<size_t>(rank)];
      text << "  rank " << rank << ": " << dealer_.finishedBy(rank) << " tiles";
      if (rank > 0) {
        text << ", rendering " << r.seconds << " s, waiting for tiles " << r.waitingSeconds << " s, sending "
             << r.sendingSeconds << " s";
      }
      text << "\n";
    }
    std::cerr << text.str();
  }

  MpiWorld& world_;
  const RenderOptions& options_;
  const TestHooks hooks_;
  const double clock_;  // the frame's (test hooks)
  const Tile region_;
  TileRenderer renderer_;
  const std::vector<int> wanted_;
  RenderState state_;
  cluster::TileDealer dealer_;
  std::vector<std::uint64_t> rays_;
  std::vector<cluster::RankStatistics> rankStatistics_;
  std::vector<bool> stoppingSeen_;
  int statisticsReceived_ = 0;
  int stoppedAnswers_ = 0;
  int doneAtStart_ = 0;
  RenderDisplay* display_ = nullptr;

  std::mutex localMutex_;  // guards the two below
  std::vector<int> localFinished_;
  std::optional<cluster::Failure> localFailure_;
  std::atomic<bool> stopLocal_{false};
  std::atomic<bool> localDone_{false};
};

// Rank 0's part of one image: the scene `evaluate` makes (the names it binds returned in
// `names`) sent to the other ranks, then the tiles dealt, gathered, written to options.output.
// If the scene cannot be made, the other ranks are told so (an empty message: they end) and
// the error is thrown.
int coordinateImage(MpiWorld& world, const RenderOptions& options,
                    const std::function<Evaluation(NamedValues& names)>& evaluate, bool& sceneSent) {
  Evaluation evaluation;
  NamedValues names;
  std::string bundle;
  std::exception_ptr failure;
  try {
    evaluation = evaluate(names);
    bundle = sceneBundleBytes(options.input, evaluation.filesRead, names);
  } catch (...) {
    failure = std::current_exception();
    bundle.clear();  // says "no scene" to the other ranks, which then end
  }
  world.broadcast(bundle, 0);
  if (failure) std::rethrow_exception(failure);
  sceneSent = true;
  std::optional<Coordinator> coordinator;
  try {
    coordinator.emplace(world, options, evaluation, names);  // reads a --continue state: may refuse it
  } catch (...) {
    for (int rank = 1; rank < world.size(); ++rank) world.send(rank, int(Tag::stop), {});
    throw;
  }
  return coordinator->run();
}

// Rank 0: one image, or the frames in turn; at the end an empty scene message tells the
// other ranks there is no more to render.
int coordinate(MpiWorld& world, const RenderOptions& options, const std::optional<FramesToRender>& frames) {
  std::optional<FrameScenes> scenes;
  const auto scene = [&](const NamedValues& frameNames) {
    return [&, frameNames](NamedValues& names) {
      if (!scenes) scenes.emplace(options.input);
      Evaluation evaluation = scenes->evaluate(frameNames);
      names = scenes->names(frameNames);
      return evaluation;
    };
  };
  bool sceneSent = false;
  if (!frames) return coordinateImage(world, options, scene({}), sceneSent);  // the workers end after one image
  const auto noMoreFrames = [&] {
    std::string none;
    world.broadcast(none, 0);
  };
  RenderOptions job = options;
  const FrameRange& range = frames->range;
  const std::vector<int> finished = finishedFrames(options, frames->output, range);
  for (int frame = range.first; frame <= range.last; ++frame) {
    if (std::binary_search(finished.begin(), finished.end(), frame)) continue;
    job.output = frameOutputPath(frames->output, frame, range);
    sceneSent = false;
    int status = 0;
    try {
      status = coordinateImage(world, job, scene({{"clock", clockAt(range, frame)}}), sceneSent);
    } catch (...) {
      if (sceneSent) noMoreFrames();  // the other ranks were stopped, and wait for the next frame
      throw;
    }
    if (status == interruptedExitStatus) return status;  // the launcher is ending the job
    if (status != int(exitSuccess)) {
      noMoreFrames();  // the other ranks were stopped: no later frame
      return status;
    }
  }
  noMoreFrames();
  return int(exitSuccess);
}

// The other ranks: the images rank 0 sends, until it sends none or the job ends. With
// --frames every rank takes part in the broadcast after each frame, also after a frame that
// failed (rank 0 then sends none), unless a signal is ending the job.
int work(MpiWorld& world, const RenderOptions& options, bool frames) {
  for (;;) {
    std::string bundle;
    world.broadcast(bundle, 0);
    if (bundle.empty()) return 0;  // no more; or rank 0 could not make the scene, and says why
    Worker(world, options).run(std::move(bundle));
    if (!frames || world.abandoned()) return 0;
  }
}

}  // namespace

std::optional<std::string> distributedLaunch(const RenderOptions& options) {
  if (options.distributed) return std::string("--distributed");
  return cluster::mpiLaunchVariable();
}

int distributedRender(const RenderOptions& options, const std::optional<FramesToRender>& frames) {
  if (!cluster::builtWithMpi()) {
    throw std::runtime_error("started by an MPI launcher (" + distributedLaunch(options).value_or("?") +
                             ") or with --distributed, but this hillray was built without MPI: each rank would "
                             "render the whole image; configure with libopenmpi-dev installed (docs/cluster.md)");
  }
  MpiWorld world;
  if (world.size() == 1) {
    if (frames) return renderFrames(options, frames->output, frames->range);
    FrameScenes scenes(options.input);
    const Evaluation evaluation = scenes.evaluate({});
    return renderToFile(evaluation, scenes.names({}), options);
  }
  if (world.rank() == 0) return coordinate(world, options, frames);
  return work(world, options, frames.has_value());
}

}  // namespace hillray::cli
