#include "cli/accuracy/distributed_accuracy.hpp"

#include "cli/accuracy/scene_variants.hpp"
#include "cli/rank_scene.hpp"
#include "cli/scene_loading.hpp"
#include "cluster/byte_stream.hpp"
#include "cluster/mpi_launch.hpp"
#include "cluster/mpi_world.hpp"
#include "cluster/tile_messages.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <type_traits>

namespace hillray::cli::accuracy {
namespace {

namespace fs = std::filesystem;
using cluster::Message;
using cluster::MpiWorld;
using cluster::Tag;

// One render measure() asks for.
struct TrialJob {
  std::string label;
  TracerDials tracer;
  RenderSettings settings;
  int runs = 1;
};

// What became of a render: its measurement, or why it did not render.
struct Outcome {
  bool rendered = false;
  std::string what;
  Measured measured;
};

// Notes every render measure() asks for and answers each with a black image: the list of
// renders, which depends only on the scene and the options (not on what the renders give, as
// long as none fails, and a failure only leaves out what would have used it).
class RecordingRenders : public TrialRenders {
 public:
  Measured render(const std::string& label, const TracerDials& tracer, const RenderSettings& settings,
                  int runs) override {
    jobs.push_back({label, tracer, settings, runs});
    Measured blank;
    blank.image = Image(settings.width, settings.height);
    if (settings.alpha) blank.image.alpha.assign(blank.image.pixels.size(), 0.0);
    return blank;
  }
  void progress(const std::string&) override {}
  bool runsPovray() const override { return false; }

  std::vector<TrialJob> jobs;
};

// Answers each render measure() asks for with the outcome of the recorded render it is.
class ReplayingRenders : public TrialRenders {
 public:
  ReplayingRenders(const std::vector<TrialJob>& jobs, const std::vector<Outcome>& outcomes)
      : jobs_(jobs), outcomes_(outcomes), used_(jobs.size(), false) {}

  Measured render(const std::string& label, const TracerDials& tracer, const RenderSettings&,
                  int runs) override {
    for (size_t i = 0; i < jobs_.size(); ++i) {
      if (used_[i] || jobs_[i].label != label || !(jobs_[i].tracer == tracer) || jobs_[i].runs != runs) continue;
      used_[i] = true;
      if (!outcomes_[i].rendered) throw std::runtime_error(outcomes_[i].what);
      return outcomes_[i].measured;
    }
    throw std::logic_error("accuracy: the render '" + label + "' was not among those recorded");
  }
  void progress(const std::string& line) override { std::cerr << "hillray: accuracy: " << line << "\n"; }

 private:
  const std::vector<TrialJob>& jobs_;
  const std::vector<Outcome>& outcomes_;
  std::vector<bool> used_;
};

Outcome renderJob(SceneVariants& scenes, const TrialJob& job) {
  Outcome outcome;
  try {
    const Scene scene = scenes.with(job.tracer);
    outcome.measured = renderTimed(scene, job.settings, job.runs);
    outcome.rendered = true;
  } catch (const std::exception& error) {
    outcome.what = error.what();
  }
  return outcome;
}

static_assert(std::is_trivially_copyable_v<Color>);

std::string encodeOutcome(int index, const Outcome& outcome) {
  cluster::ByteWriter out;
  out.put<std::int32_t>(index);
  out.put<std::uint8_t>(outcome.rendered ? 1 : 0);
  out.putText(outcome.what);
  const Measured& m = outcome.measured;
  out.put<double>(m.seconds);
  out.put<double>(m.cpuSeconds);
  out.put<double>(m.samplesPerPixel);
  out.put<std::int32_t>(m.image.width);
  out.put<std::int32_t>(m.image.height);
  out.put<std::uint8_t>(m.image.alpha.empty() ? 0 : 1);
  out.putRaw(m.image.pixels.data(), m.image.pixels.size() * sizeof(Color));
  out.putRaw(m.image.alpha.data(), m.image.alpha.size() * sizeof(double));
  return out.take();
}

std::pair<int, Outcome> decodeOutcome(const std::string& bytes) {
  cluster::ByteReader in(bytes, "trial result");
  const int index = in.get<std::int32_t>();
  Outcome outcome;
  outcome.rendered = in.get<std::uint8_t>() != 0;
  outcome.what = in.getText();
  Measured& m = outcome.measured;
  m.seconds = in.get<double>();
  m.cpuSeconds = in.get<double>();
  m.samplesPerPixel = in.get<double>();
  const int width = in.get<std::int32_t>();
  const int height = in.get<std::int32_t>();
  const bool alpha = in.get<std::uint8_t>() != 0;
  const std::size_t pixels = static_cast<std::size_t>(std::max(width, 0)) * static_cast<std::size_t>(std::max(height, 0));
  if (width < 0 || height < 0 || pixels * (sizeof(Color) + (alpha ? sizeof(double) : 0)) != in.left()) {
    throw std::runtime_error("a malformed trial result message");
  }
  m.image = Image(width, height);
  in.getRaw(m.image.pixels.data(), pixels * sizeof(Color));
  if (alpha) {
    m.image.alpha.resize(pixels);
    in.getRaw(m.image.alpha.data(), pixels * sizeof(double));
  }
  in.finish();
  return {index, std::move(outcome)};
}

// ---- rank 0 --------------------------------------------------------------------------

class TrialCoordinator {
 public:
  TrialCoordinator(MpiWorld& world, SceneVariants& scenes, std::vector<TrialJob> jobs)
      : world_(world), scenes_(scenes), jobs_(std::move(jobs)), outcomes_(jobs_.size()), done_(jobs_.size(), false) {}

  // Every render made, by some rank; throws (after the others are told to stop) if a rank
  // fails or disagrees on the renders.
  std::vector<Outcome> run() {
    std::jthread local([this] { renderLocally(); });
    int ranksFinished = 0;  // told there is nothing more
    std::string failure;
    while (failure.empty()) {
      bool idle = true;
      while (std::optional<Message> message = world_.tryReceive()) {
        idle = false;
        try {
          handle(*message, ranksFinished);
        } catch (const std::exception& error) {
          failure = error.what();
          break;
        }
      }
      if (!failure.empty()) break;
      if (ranksFinished == world_.size() - 1 && localDone_.load() && allDone()) break;
      if (idle) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    if (!failure.empty()) {
      stopLocal_ = true;
      local.join();
      // The others are ended by the launcher when rank 0 exits with an error: a rank in the
      // middle of a render could not hear a stop until it is done.
      world_.abandon();
      throw std::runtime_error(failure);
    }
    local.join();
    if (localFailure_) std::rethrow_exception(localFailure_);
    return std::move(outcomes_);
  }

 private:
  // The next render to make, or -1.
  int deal(int rank) {
    const std::lock_guard lock(mutex_);
    if (next_ >= static_cast<int>(jobs_.size())) return -1;
    const int index = next_++;
    std::cerr << "hillray: accuracy: " << jobs_[static_cast<size_t>(index)].label << " (rank " << rank << ", "
              << index + 1 << " of " << jobs_.size() << ")\n";
    return index;
  }

  void store(int index, Outcome outcome) {
    const std::lock_guard lock(mutex_);
    outcomes_[static_cast<size_t>(index)] = std::move(outcome);
    done_[static_cast<size_t>(index)] = true;
  }

  bool allDone() {
    const std::lock_guard lock(mutex_);
    for (const bool done : done_) {
      if (!done) return false;
    }
    return true;
  }

  void renderLocally() {
    try {
      while (!stopLocal_.load()) {
        const int index = deal(0);
        if (index < 0) break;
        store(index, renderJob(scenes_, jobs_[static_cast<size_t>(index)]));
      }
    } catch (...) {
      localFailure_ = std::current_exception();
    }
    localDone_ = true;
  }

  void handle(const Message& message, int& ranksFinished) {
    const int rank = message.source;
    switch (Tag(message.tag)) {
      case Tag::workRequest: {
        const int recorded = cluster::decodeCount(message.bytes);
        if (recorded != static_cast<int>(jobs_.size())) {
          throw std::runtime_error("rank " + std::to_string(rank) + " has " + std::to_string(recorded) +
                                   " renders to make where rank 0 has " + std::to_string(jobs_.size()) +
                                   ": the ranks do not run the same hillray on the same scene");
        }
        const int index = deal(rank);
        world_.send(rank, int(Tag::work), cluster::encodeTileList(index < 0 ? std::vector<int>{} : std::vector<int>{index}));
        if (index < 0) ++ranksFinished;
        return;
      }
      case Tag::trialDone: {
        auto [index, outcome] = decodeOutcome(message.bytes);
        if (index < 0 || index >= static_cast<int>(jobs_.size())) {
          throw std::runtime_error("rank " + std::to_string(rank) + " sent the result of an unknown render");
        }
        store(index, std::move(outcome));
        return;
      }
      case Tag::failed: {
        const cluster::Failure failure = cluster::decodeFailure(message.bytes);
        throw std::runtime_error("rank " + std::to_string(rank) + " failed: " + failure.what);
      }
      default:
        break;
    }
    throw std::runtime_error("rank " + std::to_string(rank) + " sent a message rank 0 does not take (tag " +
                             std::to_string(message.tag) + ")");
  }

  MpiWorld& world_;
  SceneVariants& scenes_;
  const std::vector<TrialJob> jobs_;
  std::mutex mutex_;  // guards next_, outcomes_, done_
  int next_ = 0;
  std::vector<Outcome> outcomes_;
  std::vector<bool> done_;
  std::atomic<bool> stopLocal_{false};
  std::atomic<bool> localDone_{false};
  std::exception_ptr localFailure_;
};

Measurements coordinate(MpiWorld& world, const AccuracyOptions& options) {
  std::optional<SceneVariants> scenes;
  std::string bundle;
  std::exception_ptr failure;
  try {
    fs::create_directories(options.outputDirectory);
    scenes.emplace(options.input);
    bundle = sceneBundleBytes(options.input, scenes->filesRead(), commandLineNames(options.input.definitions));
  } catch (...) {
    failure = std::current_exception();
    bundle.clear();  // says "no scene" to the other ranks, which then end
  }
  world.broadcast(bundle, 0);
  if (failure) std::rethrow_exception(failure);
  RecordingRenders recorder;
  measure(*scenes, options, recorder);
  std::cerr << "hillray: accuracy: " << recorder.jobs.size() << " renders shared between " << world.size()
            << " ranks\n";
  const std::vector<TrialJob> jobs = recorder.jobs;
  const std::vector<Outcome> outcomes = TrialCoordinator(world, *scenes, std::move(recorder.jobs)).run();
  ReplayingRenders replay(jobs, outcomes);
  return measure(*scenes, options, replay);
}

// ---- the other ranks ------------------------------------------------------------------

void work(MpiWorld& world, const AccuracyOptions& options) {
  std::string bundle;
  world.broadcast(bundle, 0);
  if (bundle.empty()) return;  // rank 0 could not load the scene, and says why
  std::optional<MirroredScene> mirror;
  std::optional<SceneVariants> scenes;
  RecordingRenders recorder;
  try {
    mirror.emplace(bundle, world.rank(), options.input.readAccess);
    scenes.emplace(mirror->teapotTessellation(), [&](int tessellation) { return mirror->load(tessellation); });
    measure(*scenes, options, recorder);
  } catch (const std::exception& error) {
    world.send(0, int(Tag::failed), cluster::encodeFailure({-1, "cannot load the scene: " + std::string(error.what())}));
    // Rank 0 ends the job with an error, and the launcher then ends this rank.
    world.abandon();
    world.receive(std::chrono::seconds(30));
    return;
  }
  const int count = static_cast<int>(recorder.jobs.size());
  for (;;) {
    world.send(0, int(Tag::workRequest), cluster::encodeCount(count));
    std::optional<Message> message;
    while (!message) message = world.receive(std::chrono::milliseconds(1000));
    if (message->tag != int(Tag::work)) {
      world.abandon();  // rank 0 is failing (stop): the launcher ends the job
      return;
    }
    const std::vector<int> indices = cluster::decodeTileList(message->bytes);
    if (indices.empty()) return;
    for (const int index : indices) {
      const Outcome outcome = renderJob(*scenes, recorder.jobs.at(static_cast<size_t>(index)));
      world.send(0, int(Tag::trialDone), encodeOutcome(index, outcome));
    }
  }
}

}  // namespace

bool accuracyIsDistributed(const AccuracyOptions& options) {
  return options.distributed || cluster::mpiLaunchVariable().has_value();
}

std::optional<Measurements> measureOnRanks(const AccuracyOptions& options) {
  if (!cluster::builtWithMpi()) {
    throw std::runtime_error("started by an MPI launcher or with --distributed, but this hillray was built "
                             "without MPI: each rank would measure everything; configure with libopenmpi-dev "
                             "installed (docs/cluster.md)");
  }
  MpiWorld world;
  if (world.size() == 1) {
    fs::create_directories(options.outputDirectory);
    SceneVariants scenes(options.input);
    return measure(scenes, options);
  }
  if (world.rank() == 0) return coordinate(world, options);
  work(world, options);
  return std::nullopt;
}

}  // namespace hillray::cli::accuracy
