// SPDX-License-Identifier: MIT
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/io/load_any.hpp>
#include <fuzzy/reload.hpp>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/stat.h>
#define FUZZY_HAVE_POSIX_STAT 1
#endif
#if defined(__linux__)
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <unistd.h>
#define FUZZY_HAVE_INOTIFY 1
#endif

namespace fuzzy {

namespace {

// What the watcher compares between two looks at the file. Renaming a new file over the old one
// changes the inode; an in-place write changes the size or the modification time.
struct FileSignature {
    bool exists = false;
    std::uint64_t device = 0;
    std::uint64_t inode = 0;
    std::uint64_t size = 0;
    std::int64_t mtime_ns = 0;
    friend bool operator==(const FileSignature&, const FileSignature&) = default;
};

FileSignature signature_of(const std::string& path) {
    FileSignature s;
#ifdef FUZZY_HAVE_POSIX_STAT
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return s;
    s.exists = true;
    s.device = static_cast<std::uint64_t>(st.st_dev);
    s.inode = static_cast<std::uint64_t>(st.st_ino);
    s.size = static_cast<std::uint64_t>(st.st_size);
#if defined(__APPLE__)
    s.mtime_ns = static_cast<std::int64_t>(st.st_mtimespec.tv_sec) * 1'000'000'000 + st.st_mtimespec.tv_nsec;
#else
    s.mtime_ns = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec;
#endif
#else
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return s;
    const auto time = std::filesystem::last_write_time(path, ec);
    if (ec) return s;
    s.exists = true;
    s.size = size;
    s.mtime_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(time.time_since_epoch()).count();
#endif
    return s;
}

std::optional<std::string> read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return std::nullopt;
    return std::move(text).str();
}

std::vector<std::string> names(const CompiledEngine& e, bool inputs) {
    std::vector<std::string> result;
    const std::size_t n = inputs ? e.input_count() : e.output_count();
    for (std::size_t i = 0; i < n; ++i) result.push_back(inputs ? e.input_name(i) : e.output_name(i));
    return result;
}

std::string join(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "'" : ", '") + s + "'";
    return out.empty() ? "none" : out;
}

// Empty when the interfaces agree, else what changed, in the user's words.
std::string interface_difference(const CompiledEngine& before, const CompiledEngine& after) {
    std::string difference;
    const auto in_before = names(before, true), in_after = names(after, true);
    const auto out_before = names(before, false), out_after = names(after, false);
    if (in_before != in_after) difference += "inputs were " + join(in_before) + ", now " + join(in_after);
    if (out_before != out_after) {
        if (!difference.empty()) difference += "; ";
        difference += "outputs were " + join(out_before) + ", now " + join(out_after);
    }
    return difference;
}

} // namespace

struct ReloadingEngine::Impl {
    std::string path;
    ReloadOptions options;

    // The snapshot: readers copy the pointer under the mutex, the writer swaps it under the mutex.
    mutable std::mutex snapshot_mutex;
    std::shared_ptr<const CompiledEngine> engine;
    std::atomic<std::uint64_t> generation{0};

    // Serialises reload attempts (the watcher thread and check_now()) and the callback.
    std::mutex reload_mutex;
    FileSignature last_signature;
    std::string last_text;       // the text of the last attempt, good or not
    bool recheck_content = true; // the modification time may be too coarse to see the next write

    std::mutex stop_mutex;
    std::condition_variable stop_cv;
    bool stopping = false;
    std::thread watcher;
#ifdef FUZZY_HAVE_INOTIFY
    int inotify_fd = -1;
    int wake_fd = -1;
#endif

    ~Impl() {
#ifdef FUZZY_HAVE_INOTIFY
        if (inotify_fd >= 0) ::close(inotify_fd);
        if (wake_fd >= 0) ::close(wake_fd);
#endif
    }

    // Loads `text`; nullopt and the rendered diagnostics in `message` on failure.
    std::optional<CompiledEngine> compile_text(const std::string& text, std::string& message) const {
        SourceManager sources;
        DiagnosticBag diags;
        std::optional<CompiledEngine> compiled;
        if (io::format_of_path(path) == io::Format::fcl) {
            compiled = load_string(text, path, sources, diags, options.load);
        } else if (auto library = io::load_any(sources.add(path, text), diags, io::Format::by_extension, options.load)) {
            // JSON, FLL and FIS hold one engine
            CompileOptions compile_options;
            compile_options.resolution = options.load.resolution;
            compiled = compile(library->engines.front(), compile_options);
        }
        if (!diags.empty()) {
            std::ostringstream rendered;
            render_text(rendered, diags.diagnostics(), sources);
            message = rendered.str();
        }
        if (!compiled && message.empty()) message = "error: '" + path + "' could not be loaded\n";
        return compiled;
    }

    void swap_in(CompiledEngine compiled) {
        auto next = std::make_shared<const CompiledEngine>(std::move(compiled));
        std::lock_guard lock(snapshot_mutex);
        engine = std::move(next);
        generation.fetch_add(1, std::memory_order_release);
    }

    // One look at the file. `force` reads the content even when the signature is unchanged.
    bool check(bool force) {
        std::lock_guard lock(reload_mutex);
        const FileSignature now = signature_of(path);
        if (!now.exists) return false; // between the unlink and the rename of a save, or deleted: wait
        if (!force && !recheck_content && now == last_signature) return false;
        auto text = read_file(path);
        if (!text) return false;
        // Writes within one tick of the file system's clock keep the same modification time, so
        // keep reading the content while the file is younger than a couple of seconds.
        const auto age_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                std::chrono::system_clock::now().time_since_epoch())
                                .count() -
                            now.mtime_ns;
        recheck_content = age_ns < 2'000'000'000;
        last_signature = now;
        if (*text == last_text) return false;
        last_text = std::move(*text);

        ReloadEvent event;
        event.path = path;
        std::string message;
        std::optional<CompiledEngine> compiled = compile_text(last_text, message);
        bool swapped = false;
        if (!compiled) {
            event.status = ReloadStatus::failed;
            event.message = std::move(message);
        } else {
            std::shared_ptr<const CompiledEngine> current;
            {
                std::lock_guard snapshot_lock(snapshot_mutex);
                current = engine;
            }
            const std::string difference = interface_difference(*current, *compiled);
            if (!difference.empty() && !options.accept_interface_change) {
                event.status = ReloadStatus::interface_refused;
                event.message = "error: '" + path + "' changes the engine's interface (" + difference +
                                "): the running engine is kept; restart the host or let it accept interface changes\n";
            } else {
                event.status = difference.empty() ? ReloadStatus::reloaded : ReloadStatus::interface_changed;
                event.message = std::move(message);
                if (!difference.empty())
                    event.message += "note: '" + path + "' changes the engine's interface (" + difference + ")\n";
                swap_in(std::move(*compiled));
                swapped = true;
            }
        }
        event.generation = generation.load(std::memory_order_acquire);
        if (options.on_reload) {
            try {
                options.on_reload(event);
            } catch (...) {
                // The host's callback failing must not stop the watcher.
            }
        }
        return swapped;
    }

    bool wait_for_stop(std::chrono::milliseconds interval) {
        std::unique_lock lock(stop_mutex);
        return stop_cv.wait_for(lock, interval, [this] { return stopping; });
    }

#ifdef FUZZY_HAVE_INOTIFY
    void start_inotify() {
        if (!options.use_inotify) return;
        const std::filesystem::path p(path);
        const std::filesystem::path folder = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
        inotify_fd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
        wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
        if (inotify_fd < 0 || wake_fd < 0 ||
            ::inotify_add_watch(inotify_fd, folder.string().c_str(),
                                IN_CLOSE_WRITE | IN_MODIFY | IN_MOVED_TO | IN_CREATE | IN_ATTRIB) < 0) {
            if (inotify_fd >= 0) ::close(inotify_fd);
            if (wake_fd >= 0) ::close(wake_fd);
            inotify_fd = wake_fd = -1; // polling alone still works
        }
    }

    // Waits for an event on the folder, the stop signal or the poll interval; true when stopping.
    bool wait_inotify(std::chrono::milliseconds interval) {
        pollfd fds[2] = {{inotify_fd, POLLIN, 0}, {wake_fd, POLLIN, 0}};
        const int timeout = static_cast<int>(std::min<std::int64_t>(interval.count(), std::numeric_limits<int>::max()));
        ::poll(fds, 2, timeout);
        alignas(inotify_event) char buffer[4096];
        while (::read(inotify_fd, buffer, sizeof buffer) > 0) {
            // Any event in the folder triggers a look; the look itself decides whether the file changed.
        }
        std::lock_guard lock(stop_mutex);
        return stopping;
    }
#endif

    void run() {
        for (;;) {
#ifdef FUZZY_HAVE_INOTIFY
            if (inotify_fd >= 0) {
                if (wait_inotify(options.poll_interval)) return;
            } else if (wait_for_stop(options.poll_interval)) {
                return;
            }
#else
            if (wait_for_stop(options.poll_interval)) return;
#endif
            try {
                check(false);
            } catch (...) {
                // Out of memory while reloading: keep the running engine and try again next time.
            }
        }
    }

    void start() {
        if (options.poll_interval.count() <= 0) return;
#ifdef FUZZY_HAVE_INOTIFY
        start_inotify();
#endif
        watcher = std::thread([this] { run(); });
    }

    void stop() noexcept {
        {
            std::lock_guard lock(stop_mutex);
            stopping = true;
        }
        stop_cv.notify_all();
#ifdef FUZZY_HAVE_INOTIFY
        if (wake_fd >= 0) {
            const std::uint64_t one = 1;
            [[maybe_unused]] const auto written = ::write(wake_fd, &one, sizeof one);
        }
#endif
        if (watcher.joinable() && watcher.get_id() != std::this_thread::get_id()) watcher.join();
    }
};

std::unique_ptr<ReloadingEngine> ReloadingEngine::open(std::string path, ReloadOptions options,
                                                        std::string& diagnostics) {
    auto impl = std::make_unique<Impl>();
    impl->path = std::move(path);
    impl->options = std::move(options);
    diagnostics.clear();
    impl->last_signature = signature_of(impl->path);
    auto text = read_file(impl->path);
    if (!text) {
        diagnostics = "error: cannot read '" + impl->path + "' [file-unreadable]\n";
        return nullptr;
    }
    auto compiled = impl->compile_text(*text, diagnostics);
    if (!compiled) return nullptr;
    impl->last_text = std::move(*text);
    impl->swap_in(std::move(*compiled));
    auto engine = std::unique_ptr<ReloadingEngine>(new ReloadingEngine(Construct{}, std::move(impl)));
    engine->impl_->start();
    return engine;
}

ReloadingEngine::ReloadingEngine(Construct, std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ReloadingEngine::ReloadingEngine(std::string path, ReloadOptions options) {
    std::string diagnostics;
    auto opened = open(std::move(path), std::move(options), diagnostics);
    if (!opened) throw LoadError(diagnostics);
    // Take over the opened instance's state; its watcher thread captured the Impl, which moves with it.
    impl_ = std::move(opened->impl_);
}

ReloadingEngine::~ReloadingEngine() {
    if (impl_) impl_->stop();
}

std::shared_ptr<const CompiledEngine> ReloadingEngine::acquire() const {
    std::lock_guard lock(impl_->snapshot_mutex);
    return impl_->engine;
}

std::shared_ptr<const CompiledEngine> ReloadingEngine::snapshot(std::uint64_t& generation) const {
    std::lock_guard lock(impl_->snapshot_mutex);
    generation = impl_->generation.load(std::memory_order_relaxed);
    return impl_->engine;
}

std::uint64_t ReloadingEngine::generation() const noexcept {
    return impl_->generation.load(std::memory_order_acquire);
}

bool ReloadingEngine::check_now() { return impl_->check(true); }

void ReloadingEngine::stop() noexcept { impl_->stop(); }

const std::string& ReloadingEngine::path() const noexcept { return impl_->path; }

ReloadingEvaluator::ReloadingEvaluator(const ReloadingEngine& source)
    : source_(&source), generation_(0), engine_(source.snapshot(generation_)), workspace_(*engine_) {}

bool ReloadingEvaluator::refresh() {
    if (source_->generation() == generation_) return false;
    std::uint64_t generation = 0;
    auto next = source_->snapshot(generation);
    Workspace workspace(*next);
    engine_ = std::move(next);
    workspace_ = std::move(workspace);
    generation_ = generation;
    return true;
}

bool ReloadingEvaluator::evaluate(std::span<const double> inputs, std::span<double> outputs) noexcept {
    if (inputs.size() != engine_->input_count() || outputs.size() != engine_->output_count()) {
        std::fill(outputs.begin(), outputs.end(), std::numeric_limits<double>::quiet_NaN());
        return false;
    }
    fuzzy::evaluate(*engine_, inputs, outputs, workspace_);
    return true;
}

} // namespace fuzzy
