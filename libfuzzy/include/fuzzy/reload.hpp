// SPDX-License-Identifier: MIT
#pragma once

// Hot reload: an engine that follows its rule file while the host keeps evaluating.
//
//     fuzzy::ReloadOptions options;
//     options.on_reload = [](const fuzzy::ReloadEvent& e) { std::cerr << e.message; };
//     fuzzy::ReloadingEngine rules{"rules/auv/depth.fcl", options};   // throws LoadError
//     fuzzy::ReloadingEvaluator eval{rules};                           // one per thread
//     for (;;) {                                                       // the control loop
//         eval.refresh();              // picks up a newer engine between two cycles
//         eval.evaluate(in, out);
//     }

#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/eval/workspace.hpp>
#include <fuzzy/load.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

namespace fuzzy {

enum class ReloadStatus : std::uint8_t {
    reloaded,          ///< a new engine with the same inputs and outputs is in place
    interface_changed, ///< a new engine whose inputs or outputs differ is in place (host opted in)
    failed,            ///< the file has errors (or cannot be read): the last good engine stays
    interface_refused, ///< the file is fine but its inputs or outputs differ: the last good engine stays
};

struct ReloadEvent {
    ReloadStatus status = ReloadStatus::reloaded;
    std::string path;
    /// The generation in place after the event (1 is the engine loaded at construction).
    std::uint64_t generation = 0;
    /// Rendered diagnostics in GCC/Clang form (errors for `failed`, warnings for a reload), or the
    /// explanation of an interface change; may be empty after a clean reload.
    std::string message;
};

struct ReloadOptions {
    LoadOptions load;
    /// How often the background thread looks at the file. Zero: no thread, the host calls check_now().
    std::chrono::milliseconds poll_interval{200};
    /// On Linux, also wake up on inotify events of the file's folder (the polling stays as a fallback).
    bool use_inotify = true;
    /// Accept a new engine whose input or output names or order differ (ReloadStatus::interface_changed).
    /// Hosts that accept must look their indexes up again after ReloadingEvaluator::refresh() says so.
    bool accept_interface_change = false;
    /// Called after every reload attempt, on the watcher thread (or the thread calling check_now());
    /// never twice at the same time. It must not call check_now() or destroy the ReloadingEngine.
    std::function<void(const ReloadEvent&)> on_reload;
};

/// Owns the current CompiledEngine of one rule file and replaces it when the file changes. The
/// file may be in any format io::load_any reads, chosen by its extension (FCL when unknown).
/// Detects a change by the file's identity (device, inode), size and modification time, and by
/// its content; saves that write a new file and rename it over the old one are seen like in-place
/// writes. Swaps are atomic: acquire() returns either the old or the new engine, never a mix.
/// All member functions are thread-safe.
class ReloadingEngine {
public:
    /// Loads `path` and starts watching it; throws LoadError with the rendered diagnostics when the
    /// first load fails.
    explicit ReloadingEngine(std::string path, ReloadOptions options = {});
    /// The non-throwing path: nullptr and the rendered diagnostics in `diagnostics` on failure.
    [[nodiscard]] static std::unique_ptr<ReloadingEngine> open(std::string path, ReloadOptions options,
                                                               std::string& diagnostics);
    ReloadingEngine(const ReloadingEngine&) = delete;
    ReloadingEngine& operator=(const ReloadingEngine&) = delete;
    /// Stops and joins the watcher thread. Snapshots returned by acquire() stay valid.
    ~ReloadingEngine();

    /// The engine in place now. Keep the snapshot for a whole evaluation (or control cycle).
    [[nodiscard]] std::shared_ptr<const CompiledEngine> acquire() const;
    /// Increases by one at every swap; cheap (one atomic load), for "has it changed?" checks.
    [[nodiscard]] std::uint64_t generation() const noexcept;
    /// Reads the file now on the calling thread and reloads if its content changed; true when a
    /// new engine was swapped in. Useful with poll_interval = 0 and in tests.
    bool check_now();
    /// Stops watching (idempotent); the current engine stays available.
    void stop() noexcept;
    [[nodiscard]] const std::string& path() const noexcept;

private:
    friend class ReloadingEvaluator;
    struct Impl;
    struct Construct {};
    /// The engine and its generation, read together.
    [[nodiscard]] std::shared_ptr<const CompiledEngine> snapshot(std::uint64_t& generation) const;
    ReloadingEngine(Construct, std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// One evaluating thread's view of a ReloadingEngine: a snapshot and a Workspace made for it.
/// refresh() between two evaluations switches to the newest engine (allocating a new Workspace
/// then, and only then). Not thread-safe: one per thread. Must not outlive its ReloadingEngine.
class ReloadingEvaluator {
public:
    explicit ReloadingEvaluator(const ReloadingEngine& source);

    /// Switches to the newest engine if there is one; true when it did (indexes looked up by name
    /// stay valid unless the host accepted interface changes). Forgets NC outputs' previous values.
    bool refresh();
    /// Evaluates the current snapshot; false (and every output NaN) when the span sizes do not match
    /// its input and output counts. Never throws, allocates nothing.
    bool evaluate(std::span<const double> inputs, std::span<double> outputs) noexcept;

    [[nodiscard]] const CompiledEngine& engine() const noexcept { return *engine_; }
    [[nodiscard]] Workspace& workspace() noexcept { return workspace_; }
    [[nodiscard]] std::uint64_t generation() const noexcept { return generation_; }

private:
    const ReloadingEngine* source_;
    std::uint64_t generation_;
    std::shared_ptr<const CompiledEngine> engine_;
    Workspace workspace_;
};

} // namespace fuzzy
