#include "workcell/render/frame_recorder.hpp"

#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <future>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "workcell/mujoco/handles.hpp"

namespace workcell::render {

namespace {

/// Closes a popen() stream.
struct PcloseDeleter {
  void operator()(std::FILE* f) const noexcept {
    if (f != nullptr) pclose(f);
  }
};
using PipePtr = std::unique_ptr<std::FILE, PcloseDeleter>;

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string framePath(const std::string& dir, long long frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", frame);
  return (std::filesystem::path(dir) / name).string();
}

/// Sizes of the state arrays copied per frame, in mjtNum, in packing order.
struct StateLayout {
  int nq, nv, na, nu, nmocap, nbody;
  explicit StateLayout(const mjModel* m)
      : nq(m->nq), nv(m->nv), na(m->na), nu(m->nu), nmocap(m->nmocap), nbody(m->nbody) {}
  std::size_t total() const {
    return static_cast<std::size_t>(nq + nv + na + nu + 7 * nmocap + nv + 6 * nbody);
  }
};

// one table drives both directions so pack and unpack cannot drift apart
template <class F>
void forEachArray(const StateLayout& l, mjData* d, F&& f) {
  f(d->qpos, l.nq);
  f(d->qvel, l.nv);
  f(d->act, l.na);
  f(d->ctrl, l.nu);
  f(d->mocap_pos, 3 * l.nmocap);
  f(d->mocap_quat, 4 * l.nmocap);
  f(d->qfrc_applied, l.nv);
  f(d->xfrc_applied, 6 * l.nbody);
}

}  // namespace

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string_view rest(path);
  while (true) {
    const auto colon = rest.find(':');
    // an empty PATH entry means the current directory
    const std::string_view dir = rest.substr(0, colon);
    const std::string candidate =
        (dir.empty() ? std::filesystem::path(".") : std::filesystem::path(dir)) / program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return true;
    if (colon == std::string_view::npos) return false;
    rest.remove_prefix(colon + 1);
  }
}

struct FrameRecorder::Impl {
  /// One frame in flight: the packed state, its time, overlay and frame index.
  struct Slot {
    std::vector<mjtNum> state;
    double time = 0;
    std::string overlay;
    long long frame = 0;
  };

  const mjModel* model;
  RecorderOptions opt;
  StateLayout layout;
  PipePtr video;
  std::vector<Slot> slots;

  std::mutex mutex;
  std::condition_variable readyCv, freeCv;
  std::vector<std::size_t> freeSlots;
  std::deque<std::size_t> readySlots;
  bool stopping = false;
  bool failed = false;
  std::exception_ptr error;

  long long nextFrame = 0;
  bool closed = false;
  std::atomic<int> written{0};
  std::thread thread;

  Impl(const mjModel* m, RecorderOptions o) : model(m), opt(std::move(o)), layout(m) {
    slots.resize(opt.queue);
    for (std::size_t i = 0; i < slots.size(); ++i) {
      slots[i].state.resize(layout.total());
      freeSlots.push_back(opt.queue - 1 - i);
    }
    if (!opt.video.empty()) {
      std::ostringstream cmd;
      cmd << "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " << opt.width << "x" << opt.height << " -r "
          << opt.fps << " -i - -pix_fmt yuv420p -vcodec libx264 " << shellQuote(opt.video);
      video.reset(popen(cmd.str().c_str(), "w"));
      if (!video) throw std::runtime_error("cannot start ffmpeg for " + opt.video);
    }
    // the render thread builds its GL state itself; startup errors come back through the promise
    std::promise<void> started;
    auto startedFuture = started.get_future();
    thread = std::thread([this, p = std::move(started)]() mutable { run(std::move(p)); });
    try {
      startedFuture.get();
    } catch (...) {
      stop();
      throw;
    }
  }

  void run(std::promise<void> started) {
    // a dying ffmpeg must surface as a write error on this thread, not kill the process
    sigset_t pipeSet;
    sigemptyset(&pipeSet);
    sigaddset(&pipeSet, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipeSet, nullptr);

    std::unique_ptr<OffscreenRenderer> renderer;
    mujoco::DataPtr data;
    try {
      renderer = std::make_unique<OffscreenRenderer>(model, opt.width, opt.height);
      renderer->setCamera(opt.camera);
      data = mujoco::makeData(model);  // throws mujoco::Error with MuJoCo's reason
    } catch (...) {
      started.set_exception(std::current_exception());
      return;
    }
    started.set_value();

    std::vector<unsigned char> rgb;
    while (true) {
      std::size_t idx = 0;
      bool skip = false;
      {
        std::unique_lock lock(mutex);
        readyCv.wait(lock, [&] { return !readySlots.empty() || stopping; });
        if (readySlots.empty()) break;
        idx = readySlots.front();
        readySlots.pop_front();
        skip = failed;
      }
      if (!skip) {
        try {
          renderSlot(slots[idx], *renderer, data.get(), rgb);
        } catch (...) {
          std::lock_guard lock(mutex);
          failed = true;
          error = std::current_exception();
        }
      }
      {
        std::lock_guard lock(mutex);
        freeSlots.push_back(idx);
      }
      freeCv.notify_one();
    }
    // mjr_freeContext and the OSMesa context go on the thread that created them
    renderer.reset();
  }

  void renderSlot(Slot& slot, OffscreenRenderer& renderer, mjData* d, std::vector<unsigned char>& rgb) {
    const mjtNum* src = slot.state.data();
    forEachArray(layout, d, [&](mjtNum* dst, int n) {
      std::copy(src, src + n, dst);
      src += n;
    });
    d->time = slot.time;
    mj_forward(model, d);
    renderer.render(d, rgb, slot.overlay);
    const std::string path = framePath(opt.dir, slot.frame);
    writePng(path, opt.width, opt.height, rgb);
    if (opt.on_frame) opt.on_frame(path);
    if (video && std::fwrite(rgb.data(), 1, rgb.size(), video.get()) != rgb.size())
      throw std::runtime_error("ffmpeg stopped accepting frames for " + opt.video);
    written.fetch_add(1);
  }

  void rethrowIfFailed() {
    std::lock_guard lock(mutex);
    if (failed) std::rethrow_exception(error);
  }

  void enqueue(const mjData* d, const std::string& overlay) {
    std::size_t idx = 0;
    {
      std::unique_lock lock(mutex);
      freeCv.wait(lock, [&] { return !freeSlots.empty() || failed; });
      if (failed) std::rethrow_exception(error);
      idx = freeSlots.back();
      freeSlots.pop_back();
    }
    // the slot belongs to this thread until it is pushed to the ready queue
    Slot& slot = slots[idx];
    mjtNum* dst = slot.state.data();
    forEachArray(layout, const_cast<mjData*>(d), [&](const mjtNum* src, int n) {
      std::copy(src, src + n, dst);
      dst += n;
    });
    slot.time = d->time;
    slot.overlay = overlay;
    slot.frame = nextFrame;
    {
      std::lock_guard lock(mutex);
      readySlots.push_back(idx);
    }
    readyCv.notify_one();
  }

  void offer(const mjData* d, double t, const std::string& overlay) {
    if (closed) throw std::logic_error("FrameRecorder: offer after finish");
    rethrowIfFailed();
    // frame k is due at k/fps; the tolerance absorbs the rounding of summed time steps
    while (static_cast<double>(nextFrame) / opt.fps <= t + 1e-9) {
      enqueue(d, overlay);
      ++nextFrame;
    }
  }

  void stop() {
    {
      std::lock_guard lock(mutex);
      stopping = true;
    }
    readyCv.notify_all();
    if (thread.joinable()) thread.join();
  }

  void close() {
    if (closed) return;
    closed = true;
    stop();
    if (video) {
      const int status = pclose(video.release());
      std::lock_guard lock(mutex);
      if (status != 0 && !failed) {
        failed = true;
        error = std::make_exception_ptr(
            std::runtime_error("ffmpeg failed (status " + std::to_string(status) + ") writing " + opt.video));
      }
    }
    rethrowIfFailed();
  }
};

FrameRecorder::FrameRecorder(const mjModel* model, RecorderOptions options) {
  // the missing encoder is reported before any other option problem
  if (!options.video.empty() && !onPath("ffmpeg"))
    throw std::runtime_error("--video needs ffmpeg, which is not installed");
  if (model == nullptr) throw std::invalid_argument("FrameRecorder: null model");
  if (options.width < 16 || options.width > 4096 || options.height < 16 || options.height > 4096)
    throw std::invalid_argument("FrameRecorder: image size " + std::to_string(options.width) + "x" +
                                std::to_string(options.height) + " outside 16..4096");
  if (!options.video.empty() && (options.width % 2 != 0 || options.height % 2 != 0))
    throw std::invalid_argument("FrameRecorder: video needs an even width and height (yuv420p)");
  if (!(options.fps > 0) || !std::isfinite(options.fps))
    throw std::invalid_argument("FrameRecorder: fps must be positive, got " + std::to_string(options.fps));
  if (options.queue == 0) throw std::invalid_argument("FrameRecorder: queue must hold at least one frame");
  if (options.dir.empty()) throw std::invalid_argument("FrameRecorder: empty output directory");
  validateCamera(model, options.camera);
  std::error_code ec;
  std::filesystem::create_directories(options.dir, ec);
  if (ec) throw std::runtime_error("FrameRecorder: cannot create " + options.dir + ": " + ec.message());
  impl_ = std::make_unique<Impl>(model, std::move(options));
}

FrameRecorder::~FrameRecorder() {
  if (!impl_) return;
  try {
    impl_->close();
  } catch (...) {
    // destructors do not throw; call finish() to see failures
  }
}

void FrameRecorder::offer(const mjData* d, double t, const std::string& overlay) { impl_->offer(d, t, overlay); }

bool FrameRecorder::due(double t) const {
  return static_cast<double>(impl_->nextFrame) / impl_->opt.fps <= t + 1e-9;
}

void FrameRecorder::finish(const mjData* d, double t, const std::string& overlay) {
  impl_->offer(d, t, overlay);
  impl_->close();
}

int FrameRecorder::framesWritten() const { return impl_->written.load(); }

}  // namespace workcell::render
